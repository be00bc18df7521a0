#include "audio/audio_cache.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <string>
#include <system_error>

namespace fracaleido::audio {
namespace {

struct FileIdentity {
  std::filesystem::path path;
  uintmax_t size = 0;
  std::filesystem::file_time_type modified;
  bool operator==(const FileIdentity&) const = default;
};

FileIdentity identify(const std::filesystem::path& path) {
  std::error_code error;
  FileIdentity id;
  id.path = std::filesystem::canonical(path, error);
  // A device or a pipe would block the decoder (or never end): only plain files are audio.
  if (!error && !std::filesystem::is_regular_file(id.path, error) && !error)
    throw AudioFileError("cannot open: not a regular file");
  if (!error) id.size = std::filesystem::file_size(id.path, error);
  if (!error) id.modified = std::filesystem::last_write_time(id.path, error);
  if (error) throw AudioFileError("cannot open: " + error.message());
  return id;
}

constexpr size_t kFilesKept = 2;

}  // namespace

LoadedAudio::LoadedAudio(AudioClip clip) : clip_(std::move(clip)), mono_(clip_.mono()) {}

std::shared_ptr<const Series> LoadedAudio::band(double lowHz, double highHz) const {
  const std::lock_guard lock(mutex_);
  std::shared_ptr<const Series>& slot = bands_[{lowHz, highHz}];
  if (!slot) slot = std::make_shared<const Series>(bandAmplitude(mono_, clip_.sampleRate, lowHz, highHz));
  return slot;
}

std::shared_ptr<const std::vector<double>> LoadedAudio::beats() const {
  const std::lock_guard lock(mutex_);
  if (!beats_) beats_ = std::make_shared<const std::vector<double>>(detectBeats(mono_, clip_.sampleRate));
  return beats_;
}

std::shared_ptr<const LoadedAudio> loadAudio(const std::filesystem::path& path) {
  static std::mutex mutex;
  static std::deque<std::pair<FileIdentity, std::shared_ptr<const LoadedAudio>>> kept;
  const FileIdentity id = identify(path);
  {
    const std::lock_guard lock(mutex);
    for (const auto& [known, audio] : kept)
      if (known == id) return audio;
  }
  auto audio = std::make_shared<const LoadedAudio>(decodeAudioFile(id.path));
  const std::lock_guard lock(mutex);
  kept.emplace_front(id, audio);
  if (kept.size() > kFilesKept) kept.pop_back();
  return audio;
}

}  // namespace fracaleido::audio
