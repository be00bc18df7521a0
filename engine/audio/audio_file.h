#pragma once
// Audio files through libav: any format and codec FFmpeg decodes (FLAC, WAV, MP3, AAC, Ogg...)
// read whole into memory as interleaved 32-bit float at the file's own rate and channel count,
// and the SHA-256 of a file's bytes (libavutil's). libav stays inside audio_file.cpp.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fracaleido::audio {

// Why a file cannot be used as audio: "cannot open: No such file or directory", "no audio
// stream", "cannot decode: ...". The timeline locates it at `audio.file`.
class AudioFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct AudioClip {
  int sampleRate = 0;              // Hz
  int channels = 0;                // 1 mono, 2 stereo, ...
  std::vector<float> interleaved;  // frames x channels, nominally -1..1
  std::string channelLayout;       // libav's name ("stereo", "5.1"); the muxer keeps it

  int64_t frames() const { return channels ? static_cast<int64_t>(interleaved.size()) / channels : 0; }
  double durationSeconds() const { return sampleRate ? static_cast<double>(frames()) / sampleRate : 0.0; }
  // The channels' mean, for analysis.
  std::vector<float> mono() const;
};

// Decodes the file's best audio stream. Throws AudioFileError.
AudioClip decodeAudioFile(const std::filesystem::path& path);

// The SHA-256 of the file's bytes as 64 lowercase hex digits. Throws AudioFileError when it
// cannot be read.
std::string sha256OfFile(const std::filesystem::path& path);

}  // namespace fracaleido::audio
