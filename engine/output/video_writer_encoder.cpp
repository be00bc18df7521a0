#include "output/video_writer_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/audio_fifo.h>
#include <libavutil/channel_layout.h>
#include <libavutil/mathematics.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/errors.h"

namespace fracaleido::output {
namespace {

// ---- What each codec asks of libav ----------------------------------------------------------

struct CodecSetup {
  const char* encoder;
  AVPixelFormat pixelFormat;
  bool rgb;  // planar RGB (no Y'CbCr matrix, full range)
};

CodecSetup setupOf(VideoCodec codec) {
  switch (codec) {
    case VideoCodec::H264:
      return {"libx264", AV_PIX_FMT_YUV420P, false};
    case VideoCodec::ProRes422Hq:
      return {"prores_ks", AV_PIX_FMT_YUV422P10LE, false};
    case VideoCodec::ProRes4444:
      return {"prores_ks", AV_PIX_FMT_YUV444P10LE, false};
    // FFmpeg 5.1's FFV1 rejects 8-bit gbrp; 16 bits keep everything the float frame holds
    // that a 16-bit TIFF would.
    case VideoCodec::Ffv1:
      return {"ffv1", AV_PIX_FMT_GBRP16LE, true};
  }
  return {"", AV_PIX_FMT_NONE, false};
}

// 23.976, 29.97 and 59.94 are the NTSC rates 24000/1001, 30000/1001, 60000/1001.
AVRational frameRate(double fps) {
  const double ntsc = fps * 1.001;
  if (std::abs(fps - std::round(fps)) > 1e-3 && std::abs(ntsc - std::round(ntsc)) < 1e-3)
    return {static_cast<int>(std::round(ntsc)) * 1000, 1001};
  return av_d2q(fps, 1'000'000);
}

AVColorTransferCharacteristic transferOf(DisplayEncoding encoding) {
  switch (encoding) {
    case DisplayEncoding::Srgb:
      return AVCOL_TRC_IEC61966_2_1;
    case DisplayEncoding::Bt1886:
      return AVCOL_TRC_BT709;
    case DisplayEncoding::Other:
      return AVCOL_TRC_UNSPECIFIED;
  }
  return AVCOL_TRC_UNSPECIFIED;
}

// AAC in MP4 (what every player takes); 24-bit PCM in MOV and Matroska, beside ProRes and FFV1,
// where an edit wants the samples as they are.
const char* audioEncoderFor(const AVOutputFormat& muxer) {
  return std::strcmp(muxer.name, "mp4") == 0 ? "aac" : "pcm_s24le";
}

std::string averror(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// ---- Owners of libav objects ----------------------------------------------------------------

struct FormatContextDeleter {
  void operator()(AVFormatContext* context) const {
    if (context->pb) avio_closep(&context->pb);
    avformat_free_context(context);
  }
};
struct CodecContextDeleter {
  void operator()(AVCodecContext* context) const { avcodec_free_context(&context); }
};
struct FrameDeleter {
  void operator()(AVFrame* frame) const { av_frame_free(&frame); }
};
struct PacketDeleter {
  void operator()(AVPacket* packet) const { av_packet_free(&packet); }
};
struct SwsDeleter {
  void operator()(SwsContext* context) const { sws_freeContext(context); }
};
struct ResamplerDeleter {
  void operator()(SwrContext* context) const { swr_free(&context); }
};
struct FifoDeleter {
  void operator()(AVAudioFifo* fifo) const { av_audio_fifo_free(fifo); }
};
struct ChannelLayout {
  AVChannelLayout layout{};
  ChannelLayout() = default;
  ChannelLayout(const ChannelLayout&) = delete;
  ChannelLayout& operator=(const ChannelLayout&) = delete;
  ~ChannelLayout() { av_channel_layout_uninit(&layout); }
};
struct DictionaryOwner {
  AVDictionary* dictionary = nullptr;
  ~DictionaryOwner() { av_dict_free(&dictionary); }
  void set(const char* key, const std::string& value) { av_dict_set(&dictionary, key, value.c_str(), 0); }
};

// The libav encoder; the pointers of State are libav's contexts, freed by their deleters.
class LibavEncoder final : public VideoEncoder {
 public:
  LibavEncoder(const std::filesystem::path& file, const std::string& finalName, VideoCodec codec,
               const VideoOptions& options, std::optional<audio::AudioClip> soundtrack);
  ~LibavEncoder() override;
  LibavEncoder(const LibavEncoder&) = delete;
  LibavEncoder& operator=(const LibavEncoder&) = delete;

  void encode(const DisplayFrame& frame) override;
  void finish() override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The soundtrack: the clip read from `sourceNext` on (silence where it has no samples),
// converted by swresample to the encoder's rate, layout and format, queued in `fifo`, and
// encoded in the encoder's frame size up to the end of each video frame.
struct SoundtrackStream {
  audio::AudioClip clip;
  std::unique_ptr<AVCodecContext, CodecContextDeleter> codec;
  AVStream* stream = nullptr;  // owned by `format`
  std::unique_ptr<SwrContext, ResamplerDeleter> resampler;
  std::unique_ptr<AVAudioFifo, FifoDeleter> fifo;
  std::vector<std::vector<uint8_t>> converted;  // swresample's output, one buffer per plane
  int64_t sourceNext = 0;                       // the clip's next frame to convert (may be < 0)
  int64_t sent = 0;                             // samples sent to the encoder: the next pts
  int chunk = 0;                                // samples per frame sent
};

}  // namespace

struct LibavEncoder::State {
  std::string where;  // "cannot write 'film.mp4': "
  VideoOptions options;
  std::unique_ptr<AVFormatContext, FormatContextDeleter> format;
  std::unique_ptr<AVCodecContext, CodecContextDeleter> codec;
  AVStream* stream = nullptr;  // owned by `format`
  std::unique_ptr<SwsContext, SwsDeleter> scaler;
  std::unique_ptr<AVFrame, FrameDeleter> rgb;      // RGB48: the frame, quantised to 16 bits
  std::unique_ptr<AVFrame, FrameDeleter> encoded;  // in the codec's pixel format
  std::unique_ptr<AVPacket, PacketDeleter> packet;
  int64_t nextPts = 0;
  AVRational videoRate{};

  std::optional<SoundtrackStream> audio;

  [[noreturn]] void fail(const std::string& what, int code) const {
    throw Failure(where + what + (code < 0 ? ": " + averror(code) : ""));
  }
  void check(int code, const std::string& what) const {
    if (code < 0) fail(what, code);
  }

  void openCodec(VideoCodec kind);
  void openScaler(const CodecSetup& setup);
  void openAudio(audio::AudioClip clip, double startSeconds);
  void writePackets(AVCodecContext* from, AVStream* to);
  void send(AVFrame* frame);
  int64_t audioSamplesFor(int64_t frames) const;
  void convertAudio();
  void sendAudio(int samples);
  void encodeAudioUntil(int64_t samples, bool last);
};

void LibavEncoder::State::openCodec(VideoCodec kind) {
  const CodecSetup setup = setupOf(kind);
  const AVCodec* encoder = avcodec_find_encoder_by_name(setup.encoder);
  if (!encoder) fail(std::string("this libav has no '") + setup.encoder + "' encoder", 0);
  codec.reset(avcodec_alloc_context3(encoder));
  if (!codec) fail("out of memory", 0);

  const AVRational rate = videoRate = frameRate(options.fps);
  codec->width = options.width;
  codec->height = options.height;
  codec->pix_fmt = setup.pixelFormat;
  codec->framerate = rate;
  codec->time_base = av_inv_q(rate);  // one tick per frame: pts = frame index
  codec->thread_count = 0;            // libav picks
  // Tags on the stream (and in H.264's VUI); the scaler below makes the pixels match them.
  codec->color_primaries = AVCOL_PRI_BT709;
  codec->color_trc = transferOf(options.encoding);
  codec->colorspace = setup.rgb ? AVCOL_SPC_RGB : AVCOL_SPC_BT709;
  codec->color_range = setup.rgb ? AVCOL_RANGE_JPEG : AVCOL_RANGE_MPEG;
  if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

  DictionaryOwner settings;
  switch (kind) {
    case VideoCodec::H264:
      settings.set("crf", std::to_string(options.crf.value_or(18)));
      settings.set("preset", options.preset.value_or("medium"));
      break;
    case VideoCodec::ProRes422Hq:
    case VideoCodec::ProRes4444:
      settings.set("profile", kind == VideoCodec::ProRes422Hq ? "hq" : "4444");
      settings.set("vendor", "apl0");  // what Apple's own encoder writes; some players check it
      break;
    case VideoCodec::Ffv1:
      settings.set("level", "3");  // slices and per-slice CRCs
      settings.set("slicecrc", "1");
      codec->gop_size = 1;  // every frame a keyframe: cut anywhere
      break;
  }
  check(avcodec_open2(codec.get(), encoder, &settings.dictionary), std::string("cannot open ") + setup.encoder);

  stream = avformat_new_stream(format.get(), nullptr);
  if (!stream) fail("out of memory", 0);
  stream->time_base = codec->time_base;
  stream->avg_frame_rate = rate;
  stream->r_frame_rate = rate;
  check(avcodec_parameters_from_context(stream->codecpar, codec.get()), "cannot set the stream's parameters");
  openScaler(setup);
}

void LibavEncoder::State::openScaler(const CodecSetup& setup) {
  const int w = options.width, h = options.height;
  // FULL_CHR_H_INP: average every input pixel into the subsampled chroma (not every other one).
  scaler.reset(sws_getContext(w, h, AV_PIX_FMT_RGB48LE, w, h, setup.pixelFormat,
                              SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr, nullptr, nullptr));
  if (!scaler) fail("swscale cannot convert RGB48 to " + std::string(av_get_pix_fmt_name(setup.pixelFormat)), 0);
  if (!setup.rgb) {
    // swscale's default is BT.601; the stream is tagged BT.709, so convert with BT.709 too, from
    // full-range RGB to limited-range Y'CbCr.
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    if (sws_setColorspaceDetails(scaler.get(), bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16) < 0)
      fail("swscale refuses the BT.709 matrix", 0);
  }
  rgb.reset(av_frame_alloc());
  encoded.reset(av_frame_alloc());
  packet.reset(av_packet_alloc());
  if (!rgb || !encoded || !packet) fail("out of memory", 0);
  rgb->format = AV_PIX_FMT_RGB48LE;
  encoded->format = setup.pixelFormat;
  for (AVFrame* frame : {rgb.get(), encoded.get()}) {
    frame->width = w;
    frame->height = h;
    check(av_frame_get_buffer(frame, 0), "cannot allocate a frame");
  }
  encoded->color_primaries = codec->color_primaries;
  encoded->color_trc = codec->color_trc;
  encoded->colorspace = codec->colorspace;
  encoded->color_range = codec->color_range;
}

void LibavEncoder::State::writePackets(AVCodecContext* from, AVStream* to) {
  for (;;) {
    const int result = avcodec_receive_packet(from, packet.get());
    if (result == AVERROR(EAGAIN) || result == AVERROR_EOF) return;
    check(result, "encoding failed");
    av_packet_rescale_ts(packet.get(), from->time_base, to->time_base);
    packet->stream_index = to->index;
    // Interleaved by dts with the other stream's packets: a player reads them in step.
    check(av_interleaved_write_frame(format.get(), packet.get()), "cannot write a packet");  // unrefs it
  }
}

void LibavEncoder::State::send(AVFrame* frame) {
  check(avcodec_send_frame(codec.get(), frame), "encoding failed");
  writePackets(codec.get(), stream);
}

// ---- The soundtrack -------------------------------------------------------------------------

void LibavEncoder::State::openAudio(audio::AudioClip clip, double startSeconds) {
  SoundtrackStream& a = audio.emplace();
  a.clip = std::move(clip);
  const char* name = audioEncoderFor(*format->oformat);
  const AVCodec* encoder = avcodec_find_encoder_by_name(name);
  if (!encoder) fail(std::string("this libav has no '") + name + "' encoder", 0);

  // The clip's layout, or the usual one for its channel count where the file names none.
  ChannelLayout in;
  if (av_channel_layout_from_string(&in.layout, a.clip.channelLayout.c_str()) < 0 ||
      in.layout.nb_channels != a.clip.channels || in.layout.order == AV_CHANNEL_ORDER_UNSPEC) {
    av_channel_layout_uninit(&in.layout);
    av_channel_layout_default(&in.layout, a.clip.channels);  // unspecified order past 8 channels
  }
  // The file's rate where the encoder takes it (AAC: 7.35 to 96 kHz), else 48 kHz.
  int rate = a.clip.sampleRate;
  bool rateTaken = encoder->supported_samplerates == nullptr;
  for (const int* r = encoder->supported_samplerates; r && *r; ++r) rateTaken = rateTaken || *r == rate;
  if (!rateTaken) rate = 48000;

  // The clip's layout where the encoder takes it (PCM takes any; FFmpeg 5.1's AAC lists none
  // but refuses what it has no channel map for, such as 12 unnamed channels); else stereo,
  // which swresample downmixes to.
  const bool aac = std::strcmp(name, "aac") == 0;
  const auto open = [&](const AVChannelLayout& layout) {
    a.codec.reset(avcodec_alloc_context3(encoder));
    if (!a.codec) fail("out of memory", 0);
    AVCodecContext& c = *a.codec;
    check(av_channel_layout_copy(&c.ch_layout, &layout), "cannot set the channel layout");
    c.sample_rate = rate;
    c.sample_fmt = encoder->sample_fmts ? encoder->sample_fmts[0] : AV_SAMPLE_FMT_S32;
    c.time_base = {1, rate};  // one tick per sample: pts = samples before
    // 192 kb/s for stereo; below 16 kHz AAC holds at most 6144 bits per frame and channel.
    if (aac) c.bit_rate = std::min<int64_t>(96'000, 6144LL * c.sample_rate / 1024) * c.ch_layout.nb_channels;
    if (format->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    return avcodec_open2(&c, encoder, nullptr);
  };
  ChannelLayout stereo;
  av_channel_layout_default(&stereo.layout, 2);
  if ((aac && in.layout.order == AV_CHANNEL_ORDER_UNSPEC) || open(in.layout) < 0)
    check(open(stereo.layout), std::string("cannot open ") + name);
  AVCodecContext& c = *a.codec;
  // AAC takes 1024 samples a frame, and a shorter last one (AV_CODEC_CAP_SMALL_LAST_FRAME); PCM any.
  a.chunk = c.frame_size > 0 ? c.frame_size : 1024;

  a.stream = avformat_new_stream(format.get(), nullptr);
  if (!a.stream) fail("out of memory", 0);
  a.stream->time_base = c.time_base;
  // After avcodec_open2: AAC's priming (initial_padding, 1024 samples) goes to the muxer, which
  // writes the edit list that skips it, so the first sample heard is the first sent.
  check(avcodec_parameters_from_context(a.stream->codecpar, &c), "cannot set the audio stream's parameters");

  SwrContext* resampler = nullptr;
  check(swr_alloc_set_opts2(&resampler, &c.ch_layout, c.sample_fmt, rate, &in.layout, AV_SAMPLE_FMT_FLT,
                            a.clip.sampleRate, 0, nullptr),
        "swresample cannot convert the soundtrack");
  a.resampler.reset(resampler);
  if (in.layout.order == AV_CHANNEL_ORDER_UNSPEC && av_channel_layout_compare(&in.layout, &c.ch_layout) != 0) {
    // Unnamed channels have no standard downmix: each side gets their mean.
    const int inputs = in.layout.nb_channels, outputs = c.ch_layout.nb_channels;
    const std::vector<double> mean(static_cast<size_t>(inputs * outputs), 1.0 / inputs);
    check(swr_set_matrix(resampler, mean.data(), inputs), "swresample cannot downmix the soundtrack");
  }
  check(swr_init(resampler), "swresample cannot convert the soundtrack");
  a.fifo.reset(av_audio_fifo_alloc(c.sample_fmt, c.ch_layout.nb_channels, a.chunk));
  if (!a.fifo) fail("out of memory", 0);
  a.converted.resize(av_sample_fmt_is_planar(c.sample_fmt) ? static_cast<size_t>(c.ch_layout.nb_channels) : 1);
  // swresample keeps its input's time: output sample 0 is at the clip's frame sourceNext.
  a.sourceNext = std::llround(std::clamp(startSeconds * a.clip.sampleRate, -1e15, 1e15));
}

// The audio samples that last as long as `frames` video frames (rounded to the nearest).
int64_t LibavEncoder::State::audioSamplesFor(int64_t frames) const {
  return av_rescale_rnd(frames, static_cast<int64_t>(audio->codec->sample_rate) * videoRate.den, videoRate.num,
                        AV_ROUND_NEAR_INF);
}

// Converts the next stretch of the clip (silence before its start and after its end) into the FIFO.
void LibavEncoder::State::convertAudio() {
  SoundtrackStream& a = *audio;
  constexpr int kFrames = 4096;
  const auto channels = static_cast<size_t>(a.clip.channels);
  std::vector<float> source(kFrames * channels, 0.0f);
  const int64_t from = std::max<int64_t>(a.sourceNext, 0);
  const int64_t to = std::min<int64_t>(a.sourceNext + kFrames, a.clip.frames());
  if (from < to)
    std::copy(a.clip.interleaved.begin() + static_cast<ptrdiff_t>(from * a.clip.channels),
              a.clip.interleaved.begin() + static_cast<ptrdiff_t>(to * a.clip.channels),
              source.begin() + static_cast<ptrdiff_t>((from - a.sourceNext) * a.clip.channels));
  a.sourceNext += kFrames;

  const int room = swr_get_out_samples(a.resampler.get(), kFrames);
  check(room, "swresample cannot convert the soundtrack");
  const int planeBytes = av_samples_get_buffer_size(
      nullptr, a.converted.size() == 1 ? a.codec->ch_layout.nb_channels : 1, room, a.codec->sample_fmt, 1);
  check(planeBytes, "swresample cannot convert the soundtrack");
  std::vector<uint8_t*> planes;
  for (std::vector<uint8_t>& plane : a.converted) {
    plane.resize(static_cast<size_t>(planeBytes));
    planes.push_back(plane.data());
  }
  const auto* input = reinterpret_cast<const uint8_t*>(source.data());
  const int got = swr_convert(a.resampler.get(), planes.data(), room, &input, kFrames);
  check(got, "swresample cannot convert the soundtrack");
  if (got > 0 && av_audio_fifo_write(a.fifo.get(), reinterpret_cast<void**>(planes.data()), got) < got)
    fail("out of memory", 0);
}

void LibavEncoder::State::sendAudio(int samples) {
  SoundtrackStream& a = *audio;
  const std::unique_ptr<AVFrame, FrameDeleter> frame(av_frame_alloc());
  if (!frame) fail("out of memory", 0);
  frame->nb_samples = samples;
  frame->format = a.codec->sample_fmt;
  frame->sample_rate = a.codec->sample_rate;
  check(av_channel_layout_copy(&frame->ch_layout, &a.codec->ch_layout), "cannot allocate an audio frame");
  check(av_frame_get_buffer(frame.get(), 0), "cannot allocate an audio frame");
  if (av_audio_fifo_read(a.fifo.get(), reinterpret_cast<void**>(frame->extended_data), samples) < samples)
    fail("the soundtrack's queue ran short", 0);
  frame->pts = a.sent;
  a.sent += samples;
  check(avcodec_send_frame(a.codec.get(), frame.get()), "encoding the soundtrack failed");
  writePackets(a.codec.get(), a.stream);
}

// Encodes the soundtrack up to its sample `samples`: whole frames of the encoder's size, and
// when `last`, the shorter rest too, then drains the encoder. Nothing past `samples` is sent, so
// the track ends where the video does.
void LibavEncoder::State::encodeAudioUntil(int64_t samples, bool last) {
  SoundtrackStream& a = *audio;
  while (a.sent + av_audio_fifo_size(a.fifo.get()) < samples) convertAudio();
  while (a.sent + a.chunk <= samples) sendAudio(a.chunk);
  if (!last) return;
  if (a.sent < samples) sendAudio(static_cast<int>(samples - a.sent));
  check(avcodec_send_frame(a.codec.get(), nullptr), "encoding the soundtrack failed");
  writePackets(a.codec.get(), a.stream);
}

LibavEncoder::LibavEncoder(const std::filesystem::path& file, const std::string& finalName, VideoCodec codec,
                           const VideoOptions& options, std::optional<audio::AudioClip> soundtrack)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.where = "cannot write '" + finalName + "': ";
  // libav reports progress and statistics at INFO; keep its warnings and errors only.
  av_log_set_level(AV_LOG_WARNING);
  s.options = options;
  AVFormatContext* format = nullptr;
  s.check(avformat_alloc_output_context2(&format, nullptr, nullptr, file.c_str()), "no muxer for this extension");
  s.format.reset(format);
  if (!options.comment.empty()) av_dict_set(&format->metadata, "comment", options.comment.c_str(), 0);
  s.openCodec(codec);
  if (soundtrack) s.openAudio(std::move(*soundtrack), options.soundtrack ? options.soundtrack->startSeconds : 0.0);
  s.check(avio_open(&format->pb, file.c_str(), AVIO_FLAG_WRITE), "cannot open '" + file.string() + "'");
  DictionaryOwner muxer;
  // The index (moov atom) before the media, so a player can start before the whole file is
  // there. The muxer rewrites the file at the end to get it there.
  const std::string muxerName = format->oformat->name;
  if (muxerName == "mp4" || muxerName == "mov") muxer.set("movflags", "+faststart");
  s.check(avformat_write_header(format, &muxer.dictionary), "cannot write the header");
}

LibavEncoder::~LibavEncoder() = default;

void LibavEncoder::encode(const DisplayFrame& frame) {
  State& s = *state_;
  // Float 0..1 -> 16-bit codes (rounded); swscale takes it from there to the codec's format.
  AVFrame* rgb = s.rgb.get();
  s.check(av_frame_make_writable(rgb), "cannot allocate a frame");
  const auto rowValues = static_cast<size_t>(frame.width) * 3;
  for (int y = 0; y < frame.height; ++y) {
    auto* row = reinterpret_cast<uint16_t*>(rgb->data[0] + static_cast<ptrdiff_t>(y) * rgb->linesize[0]);
    const float* source = &frame.rgb[static_cast<size_t>(y) * rowValues];
    for (size_t i = 0; i < rowValues; ++i)
      row[i] = static_cast<uint16_t>(std::clamp(source[i], 0.0f, 1.0f) * 65535.0f + 0.5f);
  }
  // The encoder may still hold a reference to the previous frame's buffers.
  s.check(av_frame_make_writable(s.encoded.get()), "cannot allocate a frame");
  sws_scale(s.scaler.get(), rgb->data, rgb->linesize, 0, frame.height, s.encoded->data, s.encoded->linesize);
  s.encoded->pts = s.nextPts++;
  s.send(s.encoded.get());
  // The sound up to this frame's end, as it goes: no song-long burst of work in finish().
  if (s.audio) s.encodeAudioUntil(s.audioSamplesFor(s.nextPts), false);
}

void LibavEncoder::finish() {
  State& s = *state_;
  s.send(nullptr);  // drain: B-frames and look-ahead come out now
  if (s.audio) s.encodeAudioUntil(s.audioSamplesFor(s.nextPts), true);
  s.check(av_write_trailer(s.format.get()), "cannot write the trailer");
  s.check(avio_closep(&s.format->pb), "cannot close the file");
}

std::unique_ptr<VideoEncoder> openVideoEncoder(const std::filesystem::path& file, const std::string& finalName,
                                               VideoCodec codec, const VideoOptions& options,
                                               std::optional<audio::AudioClip> soundtrack) {
  return std::make_unique<LibavEncoder>(file, finalName, codec, options, std::move(soundtrack));
}

}  // namespace fracaleido::output
