#pragma once
// Video files through libav (FFmpeg's libraries, not the ffmpeg program), behind a small PIMPL
// in Granite's manner: open with options, push display-referred frames, finish. The extension
// picks the container and its default codec (docs/output.md):
//   .mp4  H.264 (libx264, yuv420p, CRF + preset, +faststart)
//   .mov  ProRes 422 HQ, or 4444 (prores_ks, 10-bit 4:2:2 / 4:4:4)
//   .mkv  FFV1 lossless (16-bit planar RGB, level 3)
// Y'CbCr codecs get the BT.709 matrix in swscale (its default is BT.601) and limited range;
// every stream is tagged BT.709 primaries and matrix, and the transfer of the display the frames
// were encoded for (bt709 for Rec.1886, iec61966-2-1 for sRGB). Tags only label pixels: the
// conversion is what makes them true.
//
// Encoding runs on a thread of its own behind a queue of two frames: pushFrame returns as soon
// as the frame is queued, so the caller renders the next frame while this one is encoded, and
// never more than three frames are held. The file is written under a temporary name beside the
// final one and renamed by finish(); a failed or abandoned encode leaves nothing under the final
// name.
//
// A soundtrack (VideoOptions::soundtrack) is decoded whole when the writer opens and muxed as a
// second stream: AAC in .mp4, 24-bit PCM in .mov and .mkv, cut or padded with silence to the
// video's length, encoded frame by frame alongside the video (docs/output.md, "Soundtrack").
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "output/display_frame.h"

namespace fracaleido::output {

enum class VideoCodec { H264, ProRes422Hq, ProRes4444, Ffv1 };

// True for .mp4, .mov and .mkv (case-insensitive).
bool isVideoPath(const std::filesystem::path& path);

// "h264", "prores_hq", "prores_4444", "ffv1". UsageError("--codec", ...) with a did-you-mean
// for anything else.
VideoCodec parseVideoCodec(const std::string& name);
const char* videoCodecName(VideoCodec codec);

// The audio under a video: `file` (anything libav decodes) from the audio's own time
// `startSeconds` at the start of the first frame, so the sample at startSeconds + k / fps plays
// with frame k. Negative: silence until the audio begins; past its end: silence.
struct Soundtrack {
  std::filesystem::path file;
  double startSeconds = 0;
};

struct VideoOptions {
  int width = 0;  // pixels; frames pushed must have this size
  int height = 0;
  double fps = 30;                    // 0 < fps <= 1000; 23.976, 29.97 and 59.94 become n/1001 rates
  std::optional<VideoCodec> codec;    // nullopt: the container's default (see above)
  std::optional<int> crf;             // H.264 only: 0 (lossless) .. 51; nullopt: 18
  std::optional<std::string> preset;  // H.264 only: x264's ultrafast .. placebo; nullopt: medium
  // What the frames are encoded for; sets the transfer tag (Other: unspecified).
  DisplayEncoding encoding = DisplayEncoding::Bt1886;
  std::string comment;  // the container's comment tag, e.g. the tool version and timeline hash
  std::optional<Soundtrack> soundtrack;
};

// The codec that `path` and `options` give (the container's default unless options.codec).
// UsageError("-o", ...) for an extension that is not a video container.
VideoCodec chosenVideoCodec(const std::filesystem::path& path, const VideoOptions& options);

// Everything about `path` and `options` that can be refused before any work, as UsageError
// naming the flag: an unsupported container (-o), a codec the container does not take
// (--codec), --crf or --preset for a codec without them or out of range, --fps out of range,
// and sizes the codec's chroma subsampling cannot take (-o: odd sizes for H.264, an odd width
// for ProRes 422).
void checkVideoOptions(const std::filesystem::path& path, const VideoOptions& options);

class VideoWriter {
 public:
  // checkVideoOptions, decodes the soundtrack, then creates the temporary file and opens the
  // encoders and muxer. audio::AudioFileError when the soundtrack cannot be decoded (before
  // anything is written: the caller names its flag or key); Failure for I/O and encoder errors.
  VideoWriter(const std::filesystem::path& path, const VideoOptions& options);
  // Without a successful finish(): stops the encoder and removes the temporary file.
  ~VideoWriter();
  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;

  // Queues the next frame; blocks only while two frames are already waiting. Throws Failure
  // when the encoder has failed (its message), InternalError for a frame of the wrong size.
  void pushFrame(DisplayFrame frame);

  // Encodes what is queued, flushes the encoder, writes the trailer, renames the file onto its
  // final name. Throws Failure on error (nothing is then left under the final name). At most once.
  void finish();

  VideoCodec codec() const;
  int framesPushed() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fracaleido::output
