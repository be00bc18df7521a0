#pragma once
// Private to VideoWriter: the encoder behind its queue, single-threaded (the writer's encoder
// thread calls it). The libav implementation is video_writer_encoder.cpp, the only file that
// includes libav's headers; video_writer.cpp (the queue and its thread) reaches it through
// this interface.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "audio/audio_file.h"
#include "output/video_writer.h"

namespace fracaleido::output {

class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  // Converts (RGB -> the codec's pixel format) and encodes one frame of options.width x height,
  // then the soundtrack up to that frame's end.
  virtual void encode(const DisplayFrame& frame) = 0;
  // Drains the encoders (the soundtrack ends with the last frame), writes the trailer and closes
  // the file.
  virtual void finish() = 0;
};

// Opens the muxer on `file` (the container follows its extension) and the encoders; `soundtrack`
// is options.soundtrack's file, decoded. `finalName` is only for messages. Throws Failure.
std::unique_ptr<VideoEncoder> openVideoEncoder(const std::filesystem::path& file, const std::string& finalName,
                                               VideoCodec codec, const VideoOptions& options,
                                               std::optional<audio::AudioClip> soundtrack);

}  // namespace fracaleido::output
