#include "job/render_job.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <memory>
#include <system_error>

#include "audio/audio_file.h"
#include "core/errors.h"
#include "core/version.h"
#include "job/camera_metadata.h"
#include "job/frame_plan.h"
#include "job/frame_sink.h"
#include "job/frame_spec.h"
#include "job/frame_states.h"
#include "job/later_threads_cpu.h"
#include "job/render_session.h"
#include "job/stop_signals.h"
#include "job/video_sink.h"
#include "job/writer_thread.h"
#include "output/atomic_file.h"
#include "output/frame_pattern.h"
#include "output/image_writer.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

using Clock = std::chrono::steady_clock;

// One frame waits while the next renders: enough to overlap, and a 4K frame's buffers (133 MB
// of colour for a display output, 630 MB of planes for an EXR) are not multiplied further.
constexpr size_t kFramesWaiting = 1;

double secondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// The frames the request names, before looking at what the folder holds.
std::vector<int> askedFrames(const RenderRequest& request, int frameCount, const RenderCallbacks& callbacks) {
  const int ways = (request.frames ? 1 : 0) + (request.chunk ? 1 : 0) + (request.start || request.end ? 1 : 0);
  if (ways > 1) throw UsageError("--frames", "give one of --frames, --chunk-index/--chunk-size or --start/--end");
  const int last = frameCount - 1;
  if (request.frames) return parseFrameSpec(*request.frames, frameCount);
  int first = 0, final = last;
  if (request.chunk) {
    const FrameChunk& chunk = *request.chunk;
    if (chunk.size < 1) throw UsageError("--chunk-size", "must be at least 1, got " + std::to_string(chunk.size));
    if (chunk.index < 0) throw UsageError("--chunk-index", "must not be negative, got " + std::to_string(chunk.index));
    first = chunk.index * chunk.size;
    if (first > last)
      throw UsageError("--chunk-index", "chunk " + std::to_string(chunk.index) + " starts at frame " +
                                            std::to_string(first) + ", past the last frame (" + std::to_string(last) +
                                            ")");
    final = std::min(last, first + chunk.size - 1);
  } else if (request.start || request.end) {
    first = request.start.value_or(0);
    final = request.end.value_or(last);
    if (first < 0 || first > last)
      throw UsageError(
          "--start", "must be a frame of the timeline (0-" + std::to_string(last) + "), got " + std::to_string(first));
    if (final < first)
      throw UsageError("--end",
                       "must not be before --start (" + std::to_string(first) + "), got " + std::to_string(final));
    if (final > last) {
      // Farm managers' end tokens can overshoot the range (OpenCue #1129): clamp, and say so.
      if (callbacks.warning)
        callbacks.warning("--end " + std::to_string(final) + " is past the last frame; rendering to frame " +
                          std::to_string(last));
      final = last;
    }
  }
  std::vector<int> frames;
  for (int f = first; f <= final; ++f) frames.push_back(f);
  return frames;
}

output::FramePattern checkPattern(const std::string& text, int displayBits) {
  output::FramePattern pattern = output::FramePattern::parse(text);
  // The pattern as the user wrote it: its extension is every frame's.
  output::checkDisplayBits(output::imageFormatOrUsageError(pattern.text()), displayBits);
  output::checkOutputFolder(pattern.folder(), "-o");
  return pattern;
}

// The frames to render, after what the folder already holds.
std::vector<int> framesToRender(const output::FramePattern& pattern, const std::vector<int>& asked,
                                ExistingFrames existing) {
  const std::vector<int> there = pattern.existingFrames();
  if (there.empty() || existing == ExistingFrames::Overwrite) return asked;
  if (existing == ExistingFrames::Refuse)
    refuseExisting(
        pattern.folder(),
        std::to_string(there.size()) + " frame" + (there.size() == 1 ? "" : "s") + " of '" + pattern.text() + "'",
        there, "frames");
  return framesMissing(asked, there);
}

output::VideoOptions videoOptions(const RenderRequest& request, const timeline::Timeline& timeline,
                                  const ColorSetup& colors) {
  output::VideoOptions options;
  options.width = timeline.output.resolution.value.x;
  options.height = timeline.output.resolution.value.y;
  options.fps = timeline.output.fps.value;
  if (request.video.codec) options.codec = output::parseVideoCodec(*request.video.codec);
  options.crf = request.video.crf;
  options.preset = request.video.preset;
  options.encoding = colors.displayTransform(0).encoding;
  options.comment =
      std::string("Fracaleido ") + kVersion + "; " + timeline.displayPath + " (" + timeline.contentHash + ")";
  output::checkVideoOptions(request.output, options);
  return options;
}

// A video of every k-th frame plays at fps / k, so that it lasts as long as the timeline (a
// stepped preview at full speed would be k times too fast); frames that are not evenly spaced
// have no frame rate, and are refused.
void keepTheDuration(output::VideoOptions& video, const std::vector<int>& frames, const std::string& path,
                     const RenderCallbacks& callbacks) {
  if (frames.size() < 2) return;
  const int step = frames[1] - frames[0];
  for (size_t i = 2; i < frames.size(); ++i)
    if (frames[i] - frames[i - 1] != step)
      throw UsageError("--frames", "a video needs evenly spaced frames, got " + describeFrames(frames) +
                                       ": give one step (0-47:4) or render an image sequence");
  if (step == 1) return;
  const double timelineFps = video.fps;
  video.fps = timelineFps / step;
  if (callbacks.warning) {
    const auto number = [](double value) {
      char text[32];
      std::snprintf(text, sizeof text, "%g", value);
      return std::string(text);
    };
    const int tens = step % 100 / 10, units = step % 10;
    const char* suffix = tens == 1 || units > 3 || units == 0 ? "th" : units == 1 ? "st" : units == 2 ? "nd" : "rd";
    callbacks.warning(path + ": every " + std::to_string(step) + suffix + " frame, encoded at " + number(video.fps) +
                      " fps so that the video lasts as long as the timeline at " + number(timelineFps) + " fps");
  }
}

// The timeline's `audio:` under the video, from the audio's time at the first frame. A stepped
// video (keepTheDuration) lasts as long as the timeline, so the sound at its own speed stays in
// step. A baked timeline whose file is not on this node (a farm's) renders silent, with a warning.
void addSoundtrack(output::VideoOptions& video, const timeline::Timeline& timeline, const std::vector<int>& frames,
                   const RenderCallbacks& callbacks) {
  if (!timeline.audio || frames.empty()) return;
  const timeline::AudioSettings& audio = *timeline.audio;
  if (!audio.available) {
    if (callbacks.warning)
      callbacks.warning(timeline::Warning{FileLoc{timeline.displayPath}, "audio.file",
                                          audio.file.value + " is not here, so the video has no soundtrack"}
                            .text());
    return;
  }
  video.soundtrack = output::Soundtrack{audio.path, audio.audioTime(timeline::frameTime(timeline, frames.front()))};
}

// A device or driver failure while rendering `frame`. The frames already handed to the writer
// are still written (each atomically), so an image sequence keeps every finished frame and
// `--resume` renders the rest; a video is abandoned (the writer's destructor drains it and the
// encoder removes its temporary file): a film missing its end must not carry the final name.
Failure failureAtFrame(int frame, const Failure& error, WriterThread& writer, const std::vector<int>& handedOver,
                       bool sequence) {
  const std::string message = "frame " + std::to_string(frame) + ": " + error.what();
  if (!sequence) return Failure(message + "; the video was not written");
  try {
    writer.finish();
  } catch (const std::exception& writing) {
    return Failure(message + "; writing the frames before it failed too: " + writing.what());
  }
  if (handedOver.empty()) return Failure(message + "; no frame was complete");
  return Failure(message + "; frame" + (handedOver.size() == 1 ? " " : "s ") + describeFrames(handedOver) +
                 (handedOver.size() == 1 ? " is" : " are") + " complete (render again with --resume for the rest)");
}

}  // namespace

RenderResult renderSequence(const RenderRequest& request, const RenderCallbacks& callbacks) {
  const Clock::time_point start = Clock::now();
  // Bad input first, all of it, before a device is touched or a file is written.
  timeline::Timeline timeline = timeline::loadTimelineFile(request.timeline, request.overrides);
  if (request.resolution) timeline.output.resolution.value = *request.resolution;
  const bool toVideo = output::isVideoPath(request.output);
  std::optional<output::FramePattern> pattern;
  if (!toVideo) pattern = checkPattern(request.output, request.displayBits);
  const std::vector<int> asked = askedFrames(request, timeline::frameCount(timeline), callbacks);
  timeline::validateTimeline(timeline);
  const ColorSetup colors(request.color, &timeline, toVideo ? OutputKind::Video : OutputKind::Image);
  std::optional<output::VideoOptions> video;
  if (toVideo) {
    output::checkOutputFolder(std::filesystem::path(request.output).parent_path(), "-o");
    if (request.existing == ExistingFrames::Resume)
      throw UsageError("--resume", "a video is written in one go; --resume is for image sequences");
    output::refuseToReplace(request.output, request.existing == ExistingFrames::Overwrite);
    video = videoOptions(request, timeline, colors);
    keepTheDuration(*video, asked, request.output, callbacks);
    addSoundtrack(*video, timeline, asked, callbacks);
  }
  if (callbacks.warning) {
    for (const timeline::Warning& w : timeline.warnings) callbacks.warning(w.text());
    for (const timeline::Warning& w : timeline::cameraPathWarnings(timeline)) callbacks.warning(w.text());
  }

  RenderResult result;
  result.plan.frames = pattern ? framesToRender(*pattern, asked, request.existing) : asked;
  result.plan.skipped = static_cast<int>(asked.size() - result.plan.frames.size());
  result.plan.resolution = timeline.output.resolution.value;
  if (pattern && request.existing != ExistingFrames::Refuse)
    result.plan.removedTemporaries = removeLeftovers(*pattern, result.plan.frames);
  if (callbacks.started) callbacks.started(result.plan);
  if (result.plan.frames.empty()) {
    result.totalSeconds = secondsBetween(start, Clock::now());
    return result;
  }

  const StopSignals stopSignals;
  // A video is display-referred: AOVs only for an EXR sequence.
  RenderSession session(request.device,
                        {.aovs = pattern && output::writesAovs(*output::imageFormatForPath(pattern->pathFor(0))),
                         .plannedFrames = static_cast<int>(result.plan.frames.size())});
  // Warmed up for time 0: the colouring and AO mode every frame has.
  render::FrameRenderer& renderer =
      session.rendererFor(timeline, request.resolution.has_value(), timeline::evaluate(timeline, 0.0));

  // Every thread of the renderer and the Vulkan driver exists now; the output's start below.
  const LaterThreadsCpu outputCpu;
  std::unique_ptr<FrameSink> sink;
  if (pattern)
    sink = std::make_unique<ImageSequenceSink>(
        *pattern, colors,
        ImageSequenceSink::Settings{request.displayBits, kVersion, timeline.contentHash, timeline.displayPath,
                                    timeline.output.fps.value});
  else {
    try {
      sink = std::make_unique<VideoSink>(request.output, *video, colors);
    } catch (const audio::AudioFileError& error) {  // the soundtrack, decoded before anything is written
      throw InputError(timeline.audio->file.loc, "audio.file", timeline.audio->path.string() + ": " + error.what());
    }
  }
  // Progress is reported from the writer thread; `result` is read back only after finish().
  const Clock::time_point renderingBegan = Clock::now();
  Clock::time_point previousWritten = renderingBegan;
  const int total = static_cast<int>(result.plan.frames.size());
  const size_t capacity = request.writeInline ? 0 : kFramesWaiting;
  WriterThread writer(*sink, capacity, [&](const FrameInfo& info, double writeSeconds) {
    const Clock::time_point now = Clock::now();
    result.writeSeconds += writeSeconds;
    ++result.written;
    if (callbacks.frameDone)
      callbacks.frameDone({info.frame, result.written, total, secondsBetween(previousWritten, now),
                           secondsBetween(renderingBegan, now), info.renderSeconds});
    previousWritten = now;
  });

  double inlineOutputCpu = 0;
  std::vector<int> handedOver;  // to the writer: written unless writing fails
  // The next frame's states are evaluated on a thread of their own while this frame renders (a
  // shutter evaluates the timeline once per sample), so the device never waits on the timeline.
  // One evaluation runs at a time, as before. Those threads start after outputCpu's snapshot:
  // their CPU time is the timeline's, taken back out of the output's below.
  struct Evaluated {
    FrameStates states;
    double cpuSeconds;
  };
  double evaluationCpu = 0;
  const auto evaluateLater = [&timeline](int frame) {
    return std::async(std::launch::async, [&timeline, frame] {
      const double before = thisThreadCpuSeconds();
      FrameStates states = evaluateFrame(timeline, timeline::frameTime(timeline, frame));
      return Evaluated{std::move(states), thisThreadCpuSeconds() - before};
    });
  };
  std::future<Evaluated> upcoming = evaluateLater(result.plan.frames.front());
  for (size_t i = 0; i < result.plan.frames.size(); ++i) {
    if ((result.stoppedBySignal = StopSignals::received()) != 0) break;
    const int frame = result.plan.frames[i];
    const double t = timeline::frameTime(timeline, frame);
    const Evaluated evaluated = upcoming.get();
    const FrameStates& states = evaluated.states;
    evaluationCpu += evaluated.cpuSeconds;
    if (i + 1 < result.plan.frames.size()) upcoming = evaluateLater(result.plan.frames[i + 1]);
    const scene::FrameState& state = states.frame;
    const Clock::time_point renderStart = Clock::now();
    FrameBuffers buffers;
    try {
      buffers = renderer.render(state, states.atSamples);
    } catch (const Failure& error) {
      throw failureAtFrame(frame, error, writer, handedOver, pattern.has_value());
    }
    const double renderWall = secondsBetween(renderStart, Clock::now());
    result.renderSeconds += renderWall;
    // Inline, the frame is written on this thread, which LaterThreadsCpu leaves out.
    const double cpuBefore = request.writeInline ? thisThreadCpuSeconds() : 0;
    const double gpuSeconds = renderer.lastTimings().gpu.total();
    const double frameRenderSeconds = gpuSeconds > 0 ? gpuSeconds : renderWall;
    writer.consume({frame, t, state.background, state.exposure, frameRenderSeconds, cameraMetadata(state)},
                   std::move(buffers));
    if (request.writeInline) inlineOutputCpu += thisThreadCpuSeconds() - cpuBefore;
    handedOver.push_back(frame);
  }
  const Clock::time_point lastRendered = Clock::now();
  if (!result.stoppedBySignal) result.stoppedBySignal = StopSignals::received();
  // Stopped: image frames already rendered are still written (each atomically); a video is
  // abandoned (the writer's destructor drains it, the encoder's removes its temporary file).
  if (!result.stoppedBySignal || pattern) writer.finish();
  result.framesSeconds = secondsBetween(renderingBegan, Clock::now());
  result.tailSeconds = secondsBetween(lastRendered, Clock::now());
  result.stallSeconds = writer.blockedSeconds();
  result.outputCpuSeconds = std::max(0.0, outputCpu.seconds() + inlineOutputCpu - evaluationCpu);
  result.validationErrors = session.validationErrors();
  result.totalSeconds = secondsBetween(start, Clock::now());
  return result;
}

}  // namespace fracaleido::job
