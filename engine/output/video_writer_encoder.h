#pragma once
// Private to VideoWriter: the libav part, single-threaded (the writer's encoder thread calls
// it). libav stays inside video_writer_encoder.cpp.
#include <filesystem>
#include <memory>
#include <string>

#include "output/video_writer.h"

namespace fracaleido::output {

class LibavEncoder {
 public:
  // Opens the muxer on `file` (the container follows its extension) and the encoder.
  // `finalName` is only for messages. Throws Failure.
  LibavEncoder(const std::filesystem::path& file, const std::string& finalName, VideoCodec codec,
               const VideoOptions& options);
  ~LibavEncoder();
  LibavEncoder(const LibavEncoder&) = delete;
  LibavEncoder& operator=(const LibavEncoder&) = delete;

  // Converts (RGB -> the codec's pixel format) and encodes one frame of options.width x height.
  void encode(const DisplayFrame& frame);
  // Drains the encoder, writes the trailer and closes the file.
  void finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fracaleido::output
