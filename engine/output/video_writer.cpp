#include "output/video_writer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <string_view>
#include <thread>

#include "audio/audio_file.h"
#include "core/errors.h"
#include "core/suggest.h"
#include "output/atomic_file.h"
#include "output/video_writer_encoder.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

// ---- Containers, codecs and their options ------------------------------------------------------

struct Container {
  std::string_view extension;
  VideoCodec defaultCodec;
  std::array<std::optional<VideoCodec>, 3> accepts;
};

const Container kContainers[] = {
    {".mp4", VideoCodec::H264, {VideoCodec::H264}},
    {".mov", VideoCodec::ProRes422Hq, {VideoCodec::ProRes422Hq, VideoCodec::ProRes4444, VideoCodec::H264}},
    {".mkv", VideoCodec::Ffv1, {VideoCodec::Ffv1, VideoCodec::H264}},
};

constexpr std::string_view kCodecNames[] = {"h264", "prores_hq", "prores_4444", "ffv1"};  // VideoCodec order
constexpr std::string_view kX264Presets[] = {"ultrafast", "superfast", "veryfast", "faster",   "fast",
                                             "medium",    "slow",      "slower",   "veryslow", "placebo"};

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

const Container* containerFor(const fs::path& path) {
  const std::string extension = lowercase(path.extension().string());
  for (const Container& container : kContainers)
    if (container.extension == extension) return &container;
  return nullptr;
}

std::string acceptedNames(const Container& container) {
  std::string names;
  for (const auto& codec : container.accepts)
    if (codec) names += (names.empty() ? "" : ", ") + std::string(videoCodecName(*codec));
  return names;
}

template <size_t N>
std::string listed(const std::string_view (&names)[N]) {
  std::string text;
  for (std::string_view name : names) text += (text.empty() ? "" : ", ") + std::string(name);
  return text;
}

std::string shortText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

bool isVideoPath(const fs::path& path) { return containerFor(path) != nullptr; }

VideoCodec parseVideoCodec(const std::string& name) {
  for (size_t i = 0; i < std::size(kCodecNames); ++i)
    if (kCodecNames[i] == name) return static_cast<VideoCodec>(i);
  std::string suggestion = didYouMean(name, kCodecNames);
  if (suggestion.empty() && !name.empty()) {  // "prores": the names it starts
    std::string starting;
    for (std::string_view candidate : kCodecNames)
      if (candidate.starts_with(name)) starting += (starting.empty() ? "'" : " or '") + std::string(candidate) + "'";
    if (!starting.empty()) suggestion = " (did you mean " + starting + "?)";
  }
  throw UsageError("--codec", "unknown codec '" + name + "'" + suggestion + " (expected " + listed(kCodecNames) + ")");
}

const char* videoCodecName(VideoCodec codec) { return kCodecNames[static_cast<size_t>(codec)].data(); }

VideoCodec chosenVideoCodec(const fs::path& path, const VideoOptions& options) {
  const Container* container = containerFor(path);
  if (!container)
    throw UsageError("-o",
                     "unsupported video extension '" + path.extension().string() + "' (expected .mp4, .mov or .mkv)");
  return options.codec.value_or(container->defaultCodec);
}

void checkVideoOptions(const fs::path& path, const VideoOptions& options) {
  const VideoCodec codec = chosenVideoCodec(path, options);
  const Container& container = *containerFor(path);
  if (std::find(container.accepts.begin(), container.accepts.end(), codec) == container.accepts.end())
    throw UsageError("--codec", std::string(videoCodecName(codec)) + " does not go in " +
                                    std::string(container.extension) + " (" + std::string(container.extension) +
                                    " takes " + acceptedNames(container) + ")");
  const bool h264 = codec == VideoCodec::H264;
  if (options.crf && !h264) throw UsageError("--crf", std::string("is for H.264, not ") + videoCodecName(codec));
  if (options.crf && (*options.crf < 0 || *options.crf > 51))
    throw UsageError("--crf", "must be between 0 (lossless) and 51, got " + std::to_string(*options.crf));
  if (options.preset && !h264) throw UsageError("--preset", std::string("is for H.264, not ") + videoCodecName(codec));
  if (options.preset &&
      std::find(std::begin(kX264Presets), std::end(kX264Presets), *options.preset) == std::end(kX264Presets))
    throw UsageError("--preset", "unknown x264 preset '" + *options.preset + "'" +
                                     didYouMean(*options.preset, kX264Presets) + " (expected " + listed(kX264Presets) +
                                     ")");
  if (!(options.fps > 0 && options.fps <= 1000))
    throw UsageError("--fps", "must be above 0 and at most 1000, got " + shortText(options.fps));
  const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  if (options.width < 2 || options.height < 2) throw UsageError("-o", "a video needs at least 2x2 pixels, got " + size);
  if (h264 && (options.width % 2 != 0 || options.height % 2 != 0))
    throw UsageError("-o", "H.264 (4:2:0) needs an even width and height, got " + size);
  if (codec == VideoCodec::ProRes422Hq && options.width % 2 != 0)
    throw UsageError("-o", "ProRes 422 needs an even width, got " + size);
  if (options.soundtrack && !std::isfinite(options.soundtrack->startSeconds))
    throw UsageError("--audio-offset", "must be a finite number of seconds");
}

// ---- The writer: a queue in front of an encoder thread -----------------------------------------

class VideoWriter::Impl {
 public:
  Impl(const fs::path& path, const VideoOptions& options, std::optional<audio::AudioClip> soundtrack)
      : options_(options),
        codec_(chosenVideoCodec(path, options)),
        file_(path),
        encoder_(openVideoEncoder(file_.tempPath(), path.string(), codec_, options, std::move(soundtrack))) {
    thread_ = std::thread([this] { encodeQueued(); });
  }

  ~Impl() { stopThread(); }  // without finish(): file_ removes the temporary file

  void push(DisplayFrame frame) {
    if (frame.width != options_.width || frame.height != options_.height || frame.rgb.size() != frame.pixelCount() * 3)
      throw InternalError("internal error: VideoWriter::pushFrame: a " + std::to_string(frame.width) + "x" +
                          std::to_string(frame.height) + " frame for a " + std::to_string(options_.width) + "x" +
                          std::to_string(options_.height) + " video");
    std::unique_lock lock(mutex_);
    if (closing_) throw InternalError("internal error: VideoWriter::pushFrame after finish()");
    changed_.wait(lock, [this] { return queue_.size() < kQueueLength || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back(std::move(frame));
    ++pushed_;
    changed_.notify_all();
  }

  void finish() {
    stopThread();
    if (error_) std::rethrow_exception(error_);
    encoder_->finish();
    file_.commit();
  }

  VideoCodec codec() const { return codec_; }
  int pushed() const { return pushed_; }

 private:
  // Two frames waiting (plus the one being encoded) are enough to keep the encoder busy while
  // the renderer works, and bound the memory a slow encoder can hold.
  static constexpr size_t kQueueLength = 2;

  void encodeQueued() {
    for (;;) {
      DisplayFrame frame;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return !queue_.empty() || closing_; });
        if (queue_.empty()) return;  // closing, and everything is encoded
        frame = std::move(queue_.front());
        queue_.pop_front();
        changed_.notify_all();
      }
      try {
        encoder_->encode(frame);
      } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        queue_.clear();
        changed_.notify_all();
        return;
      }
    }
  }

  void stopThread() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }

  VideoOptions options_;
  VideoCodec codec_;
  AtomicFile file_;                        // the temporary file, renamed by finish()
  std::unique_ptr<VideoEncoder> encoder_;  // used by the encoder thread only, then by finish() once it has stopped
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<DisplayFrame> queue_;
  bool closing_ = false;
  std::exception_ptr error_;
  int pushed_ = 0;
};

VideoWriter::VideoWriter(const fs::path& path, const VideoOptions& options) {
  checkVideoOptions(path, options);
  // Decoded before the temporary file exists: a song that cannot be read leaves nothing behind.
  std::optional<audio::AudioClip> soundtrack;
  if (options.soundtrack) soundtrack = audio::decodeAudioFile(options.soundtrack->file);
  impl_ = std::make_unique<Impl>(path, options, std::move(soundtrack));
}

VideoWriter::~VideoWriter() = default;
VideoWriter::VideoWriter(VideoWriter&&) noexcept = default;
VideoWriter& VideoWriter::operator=(VideoWriter&&) noexcept = default;

void VideoWriter::pushFrame(DisplayFrame frame) { impl_->push(std::move(frame)); }
void VideoWriter::finish() { impl_->finish(); }
VideoCodec VideoWriter::codec() const { return impl_->codec(); }
int VideoWriter::framesPushed() const { return impl_->pushed(); }

}  // namespace fracaleido::output
