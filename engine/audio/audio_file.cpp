#include "audio/audio_file.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/dict.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libavutil/sha.h>
#include <libswresample/swresample.h>
}

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>

namespace fracaleido::audio {
namespace {

std::string averror(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

struct InputDeleter {
  void operator()(AVFormatContext* context) const { avformat_close_input(&context); }
};
struct CodecDeleter {
  void operator()(AVCodecContext* context) const { avcodec_free_context(&context); }
};
struct ResamplerDeleter {
  void operator()(SwrContext* context) const { swr_free(&context); }
};
struct PacketDeleter {
  void operator()(AVPacket* packet) const { av_packet_free(&packet); }
};
struct FrameDeleter {
  void operator()(AVFrame* frame) const { av_frame_free(&frame); }
};

// Converts decoded frames to packed float at their own rate and layout, set by the first frame
// (a decoder may learn the layout only from the stream's first packet).
class FloatConverter {
 public:
  explicit FloatConverter(const AVFrame& first) {
    format_ = first.format;
    rate_ = first.sample_rate;
    av_channel_layout_copy(&layout_, &first.ch_layout);
    channels_ = layout_.nb_channels;
    if (rate_ <= 0 || channels_ <= 0) throw AudioFileError("has no sample rate or no channels");
    SwrContext* context = nullptr;
    // libswresample 4.7 takes the layouts as non-const pointers; it only reads them.
    const int status = swr_alloc_set_opts2(&context, &layout_, AV_SAMPLE_FMT_FLT, rate_, &layout_,
                                           static_cast<AVSampleFormat>(format_), rate_, 0, nullptr);
    resampler_.reset(context);
    if (status < 0 || swr_init(context) < 0) throw AudioFileError("cannot convert its samples: " + averror(status));
  }
  ~FloatConverter() { av_channel_layout_uninit(&layout_); }
  FloatConverter(const FloatConverter&) = delete;
  FloatConverter& operator=(const FloatConverter&) = delete;

  int rate() const { return rate_; }
  const AVChannelLayout& layout() const { return layout_; }

  void append(const AVFrame& frame, std::vector<float>& out) {
    // The converter reads the planes the stream began with: a stream that changes its format
    // on the way (a capture going from 5.1 to stereo) would be read past its planes.
    if (frame.format != format_ || frame.sample_rate != rate_ ||
        av_channel_layout_compare(&frame.ch_layout, &layout_) != 0)
      throw AudioFileError("changes its sample format, rate or channels part-way (convert it to one format first)");
    const size_t start = out.size();
    out.resize(start + static_cast<size_t>(frame.nb_samples) * static_cast<size_t>(channels_));
    auto* target = reinterpret_cast<uint8_t*>(out.data() + start);
    const int converted = swr_convert(resampler_.get(), &target, frame.nb_samples,
                                      const_cast<const uint8_t**>(frame.extended_data), frame.nb_samples);
    if (converted < 0) throw AudioFileError("cannot convert its samples: " + averror(converted));
    out.resize(start + static_cast<size_t>(converted) * static_cast<size_t>(channels_));
  }

 private:
  std::unique_ptr<SwrContext, ResamplerDeleter> resampler_;
  int channels_ = 0;
  int format_ = 0;
  int rate_ = 0;
  AVChannelLayout layout_{};
};

// libav's name of a layout; a WAV without a channel mask has no order ("2 channels"): the
// usual one for its count then.
std::string layoutName(const AVChannelLayout& layout) {
  AVChannelLayout named{};
  if (layout.order == AV_CHANNEL_ORDER_UNSPEC)
    av_channel_layout_default(&named, layout.nb_channels);
  else
    av_channel_layout_copy(&named, &layout);
  std::array<char, 64> text{};
  std::string name;
  if (av_channel_layout_describe(&named, text.data(), text.size()) > 0) name = text.data();
  av_channel_layout_uninit(&named);
  return name;
}

}  // namespace

std::vector<float> AudioClip::mono() const {
  std::vector<float> out(static_cast<size_t>(frames()));
  const auto c = static_cast<size_t>(channels);
  for (size_t i = 0; i < out.size(); ++i) {
    float sum = 0;
    for (size_t k = 0; k < c; ++k) sum += interleaved[i * c + k];
    out[i] = sum / static_cast<float>(c);
  }
  return out;
}

AudioClip decodeAudioFile(const std::filesystem::path& path) {
  // Our messages say what went wrong; libav's own lines would only repeat them on stderr.
  av_log_set_level(AV_LOG_QUIET);
  AVFormatContext* opened = nullptr;
  // Local files only: a playlist format (HLS, concat) must not reach out to other protocols.
  AVDictionary* options = nullptr;
  av_dict_set(&options, "protocol_whitelist", "file", 0);
  const int openStatus = avformat_open_input(&opened, path.c_str(), nullptr, &options);
  av_dict_free(&options);
  if (openStatus < 0) throw AudioFileError("cannot open: " + averror(openStatus));
  const std::unique_ptr<AVFormatContext, InputDeleter> input(opened);
  if (const int status = avformat_find_stream_info(input.get(), nullptr); status < 0)
    throw AudioFileError("cannot read its streams: " + averror(status));

  const AVCodec* decoder = nullptr;
  const int stream = av_find_best_stream(input.get(), AVMEDIA_TYPE_AUDIO, -1, -1, &decoder, 0);
  if (stream < 0 || !decoder) throw AudioFileError("has no audio stream libav can decode");
  const std::unique_ptr<AVCodecContext, CodecDeleter> codec(avcodec_alloc_context3(decoder));
  if (!codec) throw AudioFileError("cannot allocate a decoder");
  codec->pkt_timebase = input->streams[stream]->time_base;
  if (avcodec_parameters_to_context(codec.get(), input->streams[stream]->codecpar) < 0 ||
      avcodec_open2(codec.get(), decoder, nullptr) < 0)
    throw AudioFileError(std::string("cannot open its ") + decoder->name + " decoder");
  AudioClip clip;
  // Room for the whole stream as the container states its length (plus a second), so a long
  // song is not copied while the vector doubles, nor held at twice its size.
  const AVStream& audioStream = *input->streams[stream];
  double seconds = 0;
  if (audioStream.duration > 0)
    seconds = static_cast<double>(audioStream.duration) * av_q2d(audioStream.time_base);
  else if (input->duration > 0)
    seconds = static_cast<double>(input->duration) / AV_TIME_BASE;
  if (seconds > 0 && seconds < 6 * 3600)
    clip.interleaved.reserve(static_cast<size_t>((seconds + 1) * codec->sample_rate) *
                             static_cast<size_t>(codec->ch_layout.nb_channels));
  std::optional<FloatConverter> converter;
  const std::unique_ptr<AVPacket, PacketDeleter> packet(av_packet_alloc());
  const std::unique_ptr<AVFrame, FrameDeleter> frame(av_frame_alloc());
  const auto drain = [&] {
    for (;;) {
      const int status = avcodec_receive_frame(codec.get(), frame.get());
      if (status == AVERROR(EAGAIN) || status == AVERROR_EOF) return;
      if (status < 0) throw AudioFileError("cannot decode: " + averror(status));
      if (!converter) converter.emplace(*frame);
      converter->append(*frame, clip.interleaved);
      av_frame_unref(frame.get());
    }
  };
  for (;;) {
    const int status = av_read_frame(input.get(), packet.get());
    if (status == AVERROR_EOF) break;
    if (status < 0) throw AudioFileError("cannot read: " + averror(status));
    if (packet->stream_index == stream) {
      const int sent = avcodec_send_packet(codec.get(), packet.get());
      av_packet_unref(packet.get());
      if (sent < 0 && sent != AVERROR(EAGAIN)) throw AudioFileError("cannot decode: " + averror(sent));
      drain();
    } else {
      av_packet_unref(packet.get());
    }
  }
  avcodec_send_packet(codec.get(), nullptr);
  drain();
  if (!converter) throw AudioFileError("holds no audio samples");
  clip.sampleRate = converter->rate();
  clip.channels = converter->layout().nb_channels;
  clip.channelLayout = layoutName(converter->layout());
  if (clip.frames() == 0) throw AudioFileError("holds no audio samples");
  clip.interleaved.shrink_to_fit();
  return clip;
}

std::string sha256OfFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AudioFileError(std::string("cannot open: ") + std::strerror(errno));
  struct ShaDeleter {
    void operator()(AVSHA* sha) const { av_free(sha); }
  };
  const std::unique_ptr<AVSHA, ShaDeleter> sha(av_sha_alloc());
  if (!sha || av_sha_init(sha.get(), 256) < 0) throw AudioFileError("cannot start a SHA-256");
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize got = in.gcount();
    if (got > 0) av_sha_update(sha.get(), reinterpret_cast<const uint8_t*>(buffer.data()), static_cast<size_t>(got));
  }
  if (in.bad()) throw AudioFileError("cannot read it through");
  std::array<uint8_t, 32> digest{};
  av_sha_final(sha.get(), digest.data());
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (const uint8_t byte : digest) {
    hex += kHex[byte >> 4];
    hex += kHex[byte & 15];
  }
  return hex;
}

}  // namespace fracaleido::audio
