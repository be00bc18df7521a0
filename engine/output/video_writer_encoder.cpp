#include "output/video_writer_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <cstdint>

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
struct DictionaryOwner {
  AVDictionary* dictionary = nullptr;
  ~DictionaryOwner() { av_dict_free(&dictionary); }
  void set(const char* key, const std::string& value) { av_dict_set(&dictionary, key, value.c_str(), 0); }
};

// The libav encoder; the pointers of State are libav's contexts, freed by their deleters.
class LibavEncoder final : public VideoEncoder {
 public:
  LibavEncoder(const std::filesystem::path& file, const std::string& finalName, VideoCodec codec,
               const VideoOptions& options);
  ~LibavEncoder() override;
  LibavEncoder(const LibavEncoder&) = delete;
  LibavEncoder& operator=(const LibavEncoder&) = delete;

  void encode(const DisplayFrame& frame) override;
  void finish() override;

 private:
  struct State;
  std::unique_ptr<State> state_;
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

  [[noreturn]] void fail(const std::string& what, int code) const {
    throw Failure(where + what + (code < 0 ? ": " + averror(code) : ""));
  }
  void check(int code, const std::string& what) const {
    if (code < 0) fail(what, code);
  }

  void openCodec(VideoCodec kind);
  void openScaler(const CodecSetup& setup);
  void writePackets();
  void send(AVFrame* frame);
};

void LibavEncoder::State::openCodec(VideoCodec kind) {
  const CodecSetup setup = setupOf(kind);
  const AVCodec* encoder = avcodec_find_encoder_by_name(setup.encoder);
  if (!encoder) fail(std::string("this libav has no '") + setup.encoder + "' encoder", 0);
  codec.reset(avcodec_alloc_context3(encoder));
  if (!codec) fail("out of memory", 0);

  const AVRational rate = frameRate(options.fps);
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

void LibavEncoder::State::writePackets() {
  for (;;) {
    const int result = avcodec_receive_packet(codec.get(), packet.get());
    if (result == AVERROR(EAGAIN) || result == AVERROR_EOF) return;
    check(result, "encoding failed");
    av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    check(av_interleaved_write_frame(format.get(), packet.get()), "cannot write a packet");  // unrefs it
  }
}

void LibavEncoder::State::send(AVFrame* frame) {
  check(avcodec_send_frame(codec.get(), frame), "encoding failed");
  writePackets();
}

LibavEncoder::LibavEncoder(const std::filesystem::path& file, const std::string& finalName, VideoCodec codec,
                           const VideoOptions& options)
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
}

void LibavEncoder::finish() {
  State& s = *state_;
  s.send(nullptr);  // drain: B-frames and look-ahead come out now
  s.check(av_write_trailer(s.format.get()), "cannot write the trailer");
  s.check(avio_closep(&s.format->pb), "cannot close the file");
}

std::unique_ptr<VideoEncoder> openVideoEncoder(const std::filesystem::path& file, const std::string& finalName,
                                               VideoCodec codec, const VideoOptions& options) {
  return std::make_unique<LibavEncoder>(file, finalName, codec, options);
}

}  // namespace fracaleido::output
