#pragma once
// Frames of an existing image sequence read back (for `fracaleido encode`), through
// OpenImageIO. An EXR is scene-linear (our own: premultiplied RGBA in the working space); PNG,
// TIFF and JPEG are already display-referred and are taken as they are.
#include <filesystem>
#include <string>

#include "core/frame_buffers.h"
#include "output/display_frame.h"
#include "output/image_writer.h"

namespace fracaleido::output {

struct ImageInfo {
  int width = 0;
  int height = 0;
  ImageFormat format = ImageFormat::Exr;
  std::string colorSpace;  // the file's fracaleido:colorSpace attribute, "" when it has none
  double fps = 0;          // its fracaleido:fps (the timeline's frame rate), 0 when it has none
};

// Opens the file's header only. InputError(FileLoc{path}, "", ...) for an unsupported extension,
// a file that cannot be read, or one without R, G and B channels.
ImageInfo readImageInfo(const std::filesystem::path& path);

// An EXR's R G B A as FrameBuffers::rgba (A = 1 where the file has no alpha); the other planes
// stay empty. Failure when the pixels cannot be read.
FrameBuffers readSceneLinearImage(const std::filesystem::path& path);

// A PNG/TIFF/JPEG's R G B in 0..1 (alpha, if any, is dropped). Failure when the pixels cannot be read.
DisplayFrame readDisplayImage(const std::filesystem::path& path);

}  // namespace fracaleido::output
