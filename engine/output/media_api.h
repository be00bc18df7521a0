#pragma once
// The media plug-in's entry table. Everything that needs OpenImageIO or libav (writing and
// reading image files, contact sheets, video encoding) is built as a plug-in,
// fracaleido-media.so, which the engine opens with dlopen instead of linking. Its bytes are
// embedded in the engine (media_blob.h), so the executable still needs no file beside it.
//
// Why: OpenImageIO pulls in about 250 shared libraries (OpenCV, GDAL, DICOM, codecs). The
// dynamic loader took 0.26 s to resolve and construct them before main() could start, a third
// of a whole 1280x720 `still`, and `validate`, `eval` and `--version` paid it without writing a
// pixel. Opened on a thread once the renderer is built (media_library.h), the loading overlaps
// the render instead; commands that write nothing never open it.
//
// The plug-in defines the real functions of image_writer.h, image_reader.h, contact_sheet.h
// and video_writer_encoder.h; the engine defines the same names as one-line calls through this
// table (media_calls.cpp). The plug-in exports one symbol, kMediaEntryPoint, and links its own
// copy of the few engine files it needs (core, atomic_file, image_format, display_frame):
// those hold no state, and exceptions cross the boundary because the C++ runtime matches
// their types by name.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/frame_buffers.h"
#include "output/contact_sheet.h"
#include "output/display_frame.h"
#include "output/image_reader.h"
#include "output/image_writer.h"
#include "output/video_writer_encoder.h"

namespace fracaleido::output {

// Raise when a member is added, removed or changes its type: a plug-in of another build is then
// refused rather than called wrongly.
inline constexpr int kMediaApiVersion = 2;
inline constexpr const char* kMediaEntryPoint = "fracaleido_media_api";

struct MediaApi {
  int apiVersion = kMediaApiVersion;
  const char* buildVersion = nullptr;  // core/version.h's kVersion of the plug-in's build

  void (*writeImage)(const std::filesystem::path&, const FrameBuffers&, const ImageWriteSettings&) = nullptr;
  void (*writeDisplayImage)(const std::filesystem::path&, const DisplayFrame&, const DisplayTransform&, int,
                            const ImageMetadata&) = nullptr;
  void (*writeDisplayCodes)(const std::filesystem::path&, const DisplayCodes&, const DisplayTransform&,
                            const ImageMetadata&) = nullptr;
  ImageInfo (*readImageInfo)(const std::filesystem::path&) = nullptr;
  FrameBuffers (*readSceneLinearImage)(const std::filesystem::path&) = nullptr;
  DisplayFrame (*readDisplayImage)(const std::filesystem::path&) = nullptr;
  ContactSheetLayout (*writeContactSheet)(const std::filesystem::path&, const std::vector<ContactSheetEntry>&,
                                          const ContactSheetSettings&) = nullptr;
  std::unique_ptr<VideoEncoder> (*openVideoEncoder)(const std::filesystem::path&, const std::string&, VideoCodec,
                                                    const VideoOptions&) = nullptr;
};

// The type of the plug-in's exported function.
using MediaEntryPoint = const MediaApi* (*)();

}  // namespace fracaleido::output
