#include "job/encode_job.h"

#include <chrono>
#include <vector>

#include "audio/audio_file.h"
#include "core/errors.h"
#include "core/version.h"
#include "output/atomic_file.h"
#include "output/frame_pattern.h"
#include "output/image_reader.h"
#include "output/video_writer.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kDefaultFps = 30;  // a timeline's default output.fps

// FramePattern speaks of -o (render's output); here the pattern is encode's first argument.
output::FramePattern parsePattern(const std::string& text) {
  try {
    return output::FramePattern::parse(text);
  } catch (const UsageError& error) {
    const std::string prefix = "fracaleido: error: -o: ";
    std::string message = error.what();
    if (message.starts_with(prefix)) message.erase(0, prefix.size());
    throw UsageError("encode", message);
  }
}

// The frames of the sequence: all of them from the first to the last, or an error naming the
// first gap (a video with a frame missing would run short and jump).
std::vector<int> sequenceFrames(const output::FramePattern& pattern) {
  const std::vector<int> frames = pattern.existingFrames();
  if (frames.empty()) throw UsageError("encode", "no frames match '" + pattern.text() + "'");
  for (size_t i = 1; i < frames.size(); ++i)
    if (frames[i] != frames[i - 1] + 1)
      throw UsageError("encode", "frame " + std::to_string(frames[i - 1] + 1) +
                                     " is missing: " + pattern.pathFor(frames[i - 1] + 1).string() +
                                     " does not exist (the sequence has " + std::to_string(frames.size()) +
                                     " frames from " + std::to_string(frames.front()) + " to " +
                                     std::to_string(frames.back()) + ")");
  return frames;
}

// Every frame's header, so that a frame of another size is bad input found before anything is
// written; returns the first frame's.
output::ImageInfo checkHeaders(const output::FramePattern& pattern, const std::vector<int>& frames) {
  const output::ImageInfo first = output::readImageInfo(pattern.pathFor(frames.front()));
  for (size_t i = 1; i < frames.size(); ++i) {
    const fs::path path = pattern.pathFor(frames[i]);
    const output::ImageInfo info = output::readImageInfo(path);
    if (info.width != first.width || info.height != first.height)
      throw InputError(FileLoc{path.string()}, "",
                       "is " + std::to_string(info.width) + "x" + std::to_string(info.height) +
                           ", but the sequence's first frame is " + std::to_string(first.width) + "x" +
                           std::to_string(first.height));
  }
  return first;
}

void refuseColorFlagsForDisplayImages(const ColorRequest& color) {
  const std::pair<const std::optional<std::string>*, const char*> flags[] = {
      {&color.ocio, "--ocio"}, {&color.display, "--display"}, {&color.view, "--view"}, {&color.look, "--look"}};
  for (const auto& [value, flag] : flags)
    if (value->has_value())
      throw UsageError(flag, "is for EXR frames; PNG, TIFF and JPEG frames are already display-referred");
}

// --audio and --audio-offset: refused without a video output or without each other; the
// offset in seconds (a sign, then what --time takes: "1.5s" or "1.5").
double audioOffset(const EncodeRequest& request) {
  if (request.audio && !output::isVideoPath(request.output))
    throw UsageError("--audio", "is for a video output (.mp4, .mov or .mkv), not '" + request.output.string() + "'");
  if (!request.audioOffset) return 0;
  if (!request.audio) throw UsageError("--audio-offset", "needs --audio: it says when the soundtrack starts");
  const std::string& text = *request.audioOffset;
  const bool negative = text.starts_with('-');
  const std::optional<double> seconds = timeline::parseTimeSeconds(std::string_view(text).substr(negative ? 1 : 0));
  if (!seconds) throw UsageError("--audio-offset", "expected seconds such as 1.5s or -2s, got '" + text + "'");
  return negative ? -*seconds : *seconds;
}

}  // namespace

EncodeResult encodeSequence(const EncodeRequest& request) {
  const Clock::time_point start = Clock::now();
  // The flags first (cheap), then the sequence, then the colour names.
  const double offset = audioOffset(request);
  output::VideoOptions options;
  if (request.codec) options.codec = output::parseVideoCodec(*request.codec);
  output::chosenVideoCodec(request.output, options);  // a video extension
  output::checkOutputFolder(request.output.parent_path(), "-o");
  output::refuseToReplace(request.output, request.overwrite);

  const output::FramePattern pattern = parsePattern(request.pattern);
  const std::vector<int> frames = sequenceFrames(pattern);
  const output::ImageInfo first = checkHeaders(pattern, frames);
  const bool sceneLinear = first.format == output::ImageFormat::Exr;

  // The colour path: EXR frames through OCIO from the colour space they say they are in;
  // display-referred frames as they are, tagged for the display they name (sRGB by default).
  std::optional<ColorSetup> colors;
  output::DisplayEncoding encoding = output::DisplayEncoding::Srgb;
  if (sceneLinear) {
    std::optional<color::NamedSetting> inputSpace;
    if (!first.colorSpace.empty())
      inputSpace = color::NamedSetting{
          first.colorSpace,
          color::SettingOrigin::fromKey(FileLoc{pattern.pathFor(frames.front()).string()}, "fracaleido:colorSpace")};
    colors.emplace(request.color, nullptr, OutputKind::Video, inputSpace);
    encoding = colors->displayTransform(0).encoding;
  } else {
    refuseColorFlagsForDisplayImages(request.color);
    if (!first.colorSpace.empty()) encoding = displayEncodingOf(first.colorSpace);
  }

  options.width = first.width;
  options.height = first.height;
  // The frames' own rate (our images carry their timeline's), so 24 fps frames make a 24 fps video.
  options.fps = request.fps.value_or(first.fps > 0 ? first.fps : kDefaultFps);
  options.crf = request.crf;
  options.preset = request.preset;
  options.encoding = encoding;
  options.comment = std::string("Fracaleido ") + kVersion + "; encoded from " + pattern.text();
  // The first frame plays at its own time (frame / fps), the audio at that time - offset.
  if (request.audio) options.soundtrack = output::Soundtrack{*request.audio, frames.front() / options.fps - offset};
  output::checkVideoOptions(request.output, options);

  std::optional<output::VideoWriter> opened;
  try {
    opened.emplace(request.output, options);
  } catch (const audio::AudioFileError& error) {
    throw UsageError("--audio", request.audio->string() + ": " + error.what());
  }
  output::VideoWriter& writer = *opened;
  const output::DisplayTransform transform = colors ? colors->displayTransform(0) : output::DisplayTransform{};
  for (const int frame : frames) {
    const fs::path path = pattern.pathFor(frame);
    if (sceneLinear) {
      // Premultiplied over black: an EXR carries no background.
      writer.pushFrame(output::toDisplayFrame(output::readSceneLinearImage(path), glm::vec3(0), transform));
    } else {
      writer.pushFrame(output::readDisplayImage(path));
    }
  }
  writer.finish();

  EncodeResult result;
  result.frames = static_cast<int>(frames.size());
  result.firstFrame = frames.front();
  result.lastFrame = frames.back();
  result.width = first.width;
  result.height = first.height;
  result.codec = output::videoCodecName(writer.codec());
  result.fps = options.fps;
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace fracaleido::job
