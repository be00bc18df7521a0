#pragma once
// Decoded audio and its analyses, kept for the life of the process: `fracaleido preview`
// re-reads its timeline on every edit and sweeps read one file per variant, and neither should
// decode the song again, or redo a band's FFT pass, each time. A file is known by its canonical
// path, size and modification time, so an edited file is decoded afresh. Thread-safe.
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "audio/analysis.h"
#include "audio/audio_file.h"

namespace fracaleido::audio {

class LoadedAudio {
 public:
  explicit LoadedAudio(AudioClip clip);

  const AudioClip& clip() const { return clip_; }
  const std::vector<float>& mono() const { return mono_; }
  double nyquistHz() const { return clip_.sampleRate / 2.0; }

  // bandAmplitude() of the band, computed once.
  std::shared_ptr<const Series> band(double lowHz, double highHz) const;
  // detectBeats(), computed once.
  std::shared_ptr<const std::vector<double>> beats() const;

 private:
  AudioClip clip_;
  std::vector<float> mono_;
  mutable std::mutex mutex_;
  mutable std::map<std::pair<double, double>, std::shared_ptr<const Series>> bands_;
  mutable std::shared_ptr<const std::vector<double>> beats_;
};

// The decoded file (decodeAudioFile), from the cache when it has not changed. The cache holds
// the two files used last. Throws AudioFileError.
std::shared_ptr<const LoadedAudio> loadAudio(const std::filesystem::path& path);

}  // namespace fracaleido::audio
