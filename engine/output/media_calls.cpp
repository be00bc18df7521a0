// The engine's side of the media plug-in (media_api.h): the functions of image_writer.h,
// image_reader.h, contact_sheet.h and video_writer_encoder.h that need OpenImageIO or libav,
// each a call through the plug-in's table. Their contracts are in those headers; the real
// definitions are in the plug-in's files of the same names.
#include "output/media_library.h"

namespace fracaleido::output {

void writeImage(const std::filesystem::path& path, const FrameBuffers& frame, const ImageWriteSettings& settings) {
  mediaApi().writeImage(path, frame, settings);
}

void writeDisplayImage(const std::filesystem::path& path, const DisplayFrame& frame, const DisplayTransform& display,
                       int displayBits, const ImageMetadata& metadata) {
  mediaApi().writeDisplayImage(path, frame, display, displayBits, metadata);
}

void writeDisplayCodes(const std::filesystem::path& path, const DisplayCodes& codes, const DisplayTransform& display,
                       const ImageMetadata& metadata) {
  mediaApi().writeDisplayCodes(path, codes, display, metadata);
}

ImageInfo readImageInfo(const std::filesystem::path& path) { return mediaApi().readImageInfo(path); }

FrameBuffers readSceneLinearImage(const std::filesystem::path& path) { return mediaApi().readSceneLinearImage(path); }

DisplayFrame readDisplayImage(const std::filesystem::path& path) { return mediaApi().readDisplayImage(path); }

ContactSheetLayout writeContactSheet(const std::filesystem::path& path, const std::vector<ContactSheetEntry>& entries,
                                     const ContactSheetSettings& settings) {
  return mediaApi().writeContactSheet(path, entries, settings);
}

std::unique_ptr<VideoEncoder> openVideoEncoder(const std::filesystem::path& file, const std::string& finalName,
                                               VideoCodec codec, const VideoOptions& options) {
  return mediaApi().openVideoEncoder(file, finalName, codec, options);
}

}  // namespace fracaleido::output
