#include "job/audio_jobs.h"

#include <algorithm>
#include <cmath>

#include "audio/audio_cache.h"
#include "core/errors.h"
#include "core/number_text.h"
#include "job/frame_spec.h"
#include "output/atomic_file.h"
#include "output/contact_sheet.h"
#include "output/envelope_plot.h"
#include "output/image_format.h"
#include "timeline/bake_audio.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

std::string gainText(const timeline::AudioDrive& drive) {
  const glm::dvec3 g = drive.settings().gain;
  const bool oneNumber = drive.value() == timeline::TrackValue::Number ||
                         drive.value() == timeline::TrackValue::Integer ||
                         drive.value() == timeline::TrackValue::FovDegrees;
  if (oneNumber || (g.x == g.y && g.y == g.z)) return shortestNumber(g.x);
  return "[" + shortestNumber(g.x) + ", " + shortestNumber(g.y) + ", " + shortestNumber(g.z) + "]";
}

std::string laneLabel(const timeline::DrivenValue& driven) {
  const timeline::AudioDriveSettings& s = driven.drive->settings();
  std::string what;
  switch (s.source) {
    case timeline::AudioSource::Band:
      what = "band " + shortestNumber(s.lowHz) + "-" + shortestNumber(s.highHz) + " Hz, attack " +
             shortestNumber(s.attackSeconds) + " s, release " + shortestNumber(s.releaseSeconds) + " s";
      break;
    case timeline::AudioSource::Onset:
      what = "onsets " + shortestNumber(s.lowHz) + "-" + shortestNumber(s.highHz) + " Hz, threshold " +
             shortestNumber(s.threshold) + ", release " + shortestNumber(s.releaseSeconds) + " s";
      break;
    case timeline::AudioSource::Beat:
      what = std::string(s.everyBeat == 1 ? "every beat" : "every " + std::to_string(s.everyBeat) + " beats") +
             ", release " + shortestNumber(s.releaseSeconds) + " s";
      break;
  }
  return driven.path + ": " + what + ", gain " + gainText(*driven.drive);
}

void requireDrives(const timeline::Timeline& t) {
  const FileLoc top{t.displayPath, 1, 1};
  if (!t.audio) throw InputError(top, "audio", "nothing to show: the timeline has no audio: {file: ...}");
  if (t.driven.empty())
    throw InputError(top, "audio", "nothing to show: no value has an audio drive (`audio:` beside a value)");
}

}  // namespace

AudioPlotResult plotAudioDrives(const AudioPlotRequest& request) {
  const output::ImageFormat format = output::imageFormatOrUsageError(request.output);
  if (output::imageFormatInfo(format).sceneLinear)
    throw UsageError(
        "-o", "'" + request.output.string() + "': the plot is a picture to look at: give a .png, .tif or .jpg path");
  if (request.width < 200 || request.width > 16384)
    throw UsageError("--width", "must be between 200 and 16384 pixels, got " + std::to_string(request.width));
  const timeline::Timeline t = timeline::loadTimelineFile(request.timeline, request.overrides);
  requireDrives(t);
  const int count = timeline::frameCount(t);
  AudioPlotResult result{static_cast<int>(t.driven.size()), 0, count - 1};
  if (request.frames) {
    const std::vector<int> frames = parseFrameSpec(*request.frames, count);
    result.firstFrame = frames.front();
    result.lastFrame = frames.back();
  }
  timeline::validateTimeline(t);
  output::checkOutputFolder(request.output.parent_path(), "-o");

  output::EnvelopePlot plot;
  plot.fps = t.output.fps.value;
  plot.firstFrame = result.firstFrame;
  plot.width = request.width;
  plot.title = t.audio->file.value + " in " + t.displayPath + ": frames " + std::to_string(result.firstFrame) + "-" +
               std::to_string(result.lastFrame) + " at " + shortestNumber(plot.fps) +
               " fps; grid lines at frames, brighter at seconds";
  if (t.audio->available) {
    std::shared_ptr<const audio::LoadedAudio> loaded;
    try {
      loaded = audio::loadAudio(t.audio->path);
    } catch (const audio::AudioFileError& e) {
      throw InputError(t.audio->file.loc, "audio.file", t.audio->file.value + ": " + e.what());
    }
    const timeline::AudioSettings settings = *t.audio;
    plot.waveform = [loaded, settings](double from, double to) {
      const std::vector<float>& mono = loaded->mono();
      const double rate = loaded->clip().sampleRate;
      const double a = settings.audioTime(from) * rate, b = settings.audioTime(to) * rate;
      // Silence where the audio has not started or has ended.
      if (b <= 0 || a >= static_cast<double>(mono.size())) return std::pair<float, float>{0, 0};
      const auto first = static_cast<size_t>(std::max(0.0, std::floor(a)));
      const auto last = std::min(mono.size(), std::max(first + 1, static_cast<size_t>(std::ceil(b))));
      const auto [low, high] = std::minmax_element(mono.begin() + static_cast<ptrdiff_t>(first),
                                                   mono.begin() + static_cast<ptrdiff_t>(last));
      // A lossy decoder's overshoot past full scale stays inside the strip.
      return std::pair<float, float>{std::max(*low, -1.0f), std::min(*high, 1.0f)};
    };
  } else {
    plot.waveform = [](double, double) { return std::pair<float, float>{0, 0}; };
  }
  for (const timeline::DrivenValue& driven : t.driven) {
    output::PlotLane lane;
    lane.label = laneLabel(driven);
    for (int f = result.firstFrame; f <= result.lastFrame; ++f)
      lane.values.push_back(static_cast<float>(driven.drive->signal(timeline::frameTime(t, f))));
    for (const double e : driven.drive->events()) lane.eventTimes.push_back(e + t.audio->offsetSeconds.value);
    plot.lanes.push_back(std::move(lane));
  }
  output::writeEnvelopePlot(request.output, plot, output::kDefaultContactSheetFont);
  return result;
}

BakeAudioResult bakeAudioFile(const BakeAudioRequest& request) {
  output::refuseToReplace(request.output, request.overwrite);
  output::checkOutputFolder(request.output.parent_path(), "-o");
  const timeline::BakedTimeline baked = timeline::bakeAudio(request.timeline, request.overrides, request.output);
  output::writeTextFileAtomically(request.output, baked.text);
  return {baked.drives, baked.frames};
}

}  // namespace fracaleido::job
