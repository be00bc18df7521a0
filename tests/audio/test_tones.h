#pragma once
// Audio made by the tests: sine bursts in known bands at known times, written as 16-bit PCM WAV
// (libav decodes it like any other file). Header-only: the audio, output, timeline and CLI
// suites share it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace fracaleido::testing {

struct ToneBurst {
  double startSeconds = 0;
  double lengthSeconds = 0;
  double frequencyHz = 0;
  double amplitude = 0.5;
};

// Mono samples at `sampleRate` for `seconds`, the bursts added (each with 2 ms raised-cosine
// edges, so no click spreads energy into other bands).
inline std::vector<float> toneBursts(int sampleRate, double seconds, const std::vector<ToneBurst>& bursts) {
  std::vector<float> samples(static_cast<size_t>(std::lround(seconds * sampleRate)), 0.0f);
  for (const ToneBurst& b : bursts) {
    const auto first = static_cast<size_t>(std::lround(b.startSeconds * sampleRate));
    const auto count = static_cast<size_t>(std::lround(b.lengthSeconds * sampleRate));
    const double edge = 0.002 * sampleRate;
    for (size_t i = 0; i < count && first + i < samples.size(); ++i) {
      const double n = static_cast<double>(i);
      const double fromEnd = static_cast<double>(count - 1 - i);
      double gain = 1;
      if (n < edge) gain = 0.5 - 0.5 * std::cos(std::numbers::pi * n / edge);
      if (fromEnd < edge) gain = 0.5 - 0.5 * std::cos(std::numbers::pi * fromEnd / edge);
      samples[first + i] +=
          static_cast<float>(b.amplitude * gain * std::sin(2 * std::numbers::pi * b.frequencyHz * n / sampleRate));
    }
  }
  return samples;
}

// Writes interleaved samples (frames x channels) as a 16-bit PCM WAV file.
inline void writeWav(const std::filesystem::path& path, int sampleRate, int channels,
                     const std::vector<float>& interleaved) {
  std::ofstream out(path, std::ios::binary);
  const auto put32 = [&](uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
  const auto put16 = [&](uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
  const auto dataBytes = static_cast<uint32_t>(interleaved.size() * 2);
  out.write("RIFF", 4);
  put32(36 + dataBytes);
  out.write("WAVEfmt ", 8);
  put32(16);
  put16(1);  // PCM
  put16(static_cast<uint16_t>(channels));
  put32(static_cast<uint32_t>(sampleRate));
  put32(static_cast<uint32_t>(sampleRate * channels * 2));
  put16(static_cast<uint16_t>(channels * 2));
  put16(16);
  out.write("data", 4);
  put32(dataBytes);
  for (const float s : interleaved) {
    const auto v = static_cast<int16_t>(std::lround(std::clamp(s, -1.0f, 1.0f) * 32767.0f));
    out.write(reinterpret_cast<const char*>(&v), 2);
  }
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace fracaleido::testing
