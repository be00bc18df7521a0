#pragma once
// Private to VideoWriter: the encoder behind its queue, single-threaded (the writer's encoder
// thread calls it). The libav implementation lives in the media plug-in
// (video_writer_encoder.cpp, media_api.h); VideoWriter reaches it through this interface, so
// the engine itself links no libav.
#include <filesystem>
#include <memory>
#include <string>

#include "output/video_writer.h"

namespace fracaleido::output {

class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  // Converts (RGB -> the codec's pixel format) and encodes one frame of options.width x height.
  virtual void encode(const DisplayFrame& frame) = 0;
  // Drains the encoder, writes the trailer and closes the file.
  virtual void finish() = 0;
};

// Opens the muxer on `file` (the container follows its extension) and the encoder.
// `finalName` is only for messages. Throws Failure.
std::unique_ptr<VideoEncoder> openVideoEncoder(const std::filesystem::path& file, const std::string& finalName,
                                               VideoCodec codec, const VideoOptions& options);

}  // namespace fracaleido::output
