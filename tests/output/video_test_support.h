#pragma once
// For the video tests: ffprobe's view of a file, libav decoding it back, and test frames.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "output/display_frame.h"

namespace fracaleido::output::testing {

// `ffprobe -show_entries` of the first video stream (and the container), as key -> value.
inline std::map<std::string, std::string> probe(const std::filesystem::path& file) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,codec_tag_string,profile,width,height,pix_fmt,r_frame_rate,nb_read_frames,color_range,"
      "color_space,color_transfer,color_primaries:format=format_name:format_tags=comment "
      "-of default=noprint_wrappers=1 '" +
      file.string() + "' 2>&1";
  std::map<std::string, std::string> entries;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return entries;
  char line[512];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string text(line);
    if (!text.empty() && text.back() == '\n') text.pop_back();
    const size_t equals = text.find('=');
    if (equals != std::string::npos)
      entries[text.substr(0, equals)] = text.substr(equals + 1);
    else
      entries["error"] += text;
  }
  ::pclose(pipe);
  return entries;
}

// Decodes every frame of the first video stream with libav and hands each to `visit` in its
// native pixel format. Returns the number of frames decoded (-1 when the file cannot be opened).
inline int decodeFrames(const std::filesystem::path& file, const std::function<void(const AVFrame&)>& visit) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, file.c_str(), nullptr, nullptr) < 0) return -1;
  std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> formatOwner(
      format, [](AVFormatContext* f) { avformat_close_input(&f); });
  avformat_find_stream_info(format, nullptr);
  const AVCodec* decoder = nullptr;
  const int stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (stream < 0 || !decoder) return -1;
  std::unique_ptr<AVCodecContext, void (*)(AVCodecContext*)> codec(avcodec_alloc_context3(decoder),
                                                                   [](AVCodecContext* c) { avcodec_free_context(&c); });
  avcodec_parameters_to_context(codec.get(), format->streams[stream]->codecpar);
  if (avcodec_open2(codec.get(), decoder, nullptr) < 0) return -1;
  std::unique_ptr<AVFrame, void (*)(AVFrame*)> frame(av_frame_alloc(), [](AVFrame* f) { av_frame_free(&f); });
  std::unique_ptr<AVPacket, void (*)(AVPacket*)> packet(av_packet_alloc(), [](AVPacket* p) { av_packet_free(&p); });
  int decoded = 0;
  const auto drain = [&] {
    while (avcodec_receive_frame(codec.get(), frame.get()) == 0) {
      visit(*frame);
      ++decoded;
    }
  };
  while (av_read_frame(format, packet.get()) >= 0) {
    if (packet->stream_index == stream && avcodec_send_packet(codec.get(), packet.get()) == 0) drain();
    av_packet_unref(packet.get());
  }
  avcodec_send_packet(codec.get(), nullptr);
  drain();
  return decoded;
}

// A display-referred test frame: a smooth pattern that moves with `index`.
inline DisplayFrame gradientFrame(int width, int height, int index) {
  DisplayFrame frame{width, height, {}};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      frame.rgb.insert(frame.rgb.end(), {static_cast<float>((x + index) % width) / static_cast<float>(width - 1),
                                         static_cast<float>(y) / static_cast<float>(height - 1), 0.3f});
  return frame;
}

}  // namespace fracaleido::output::testing
