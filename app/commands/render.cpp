#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "commands/command.h"
#include "core/errors.h"
#include "job/frame_spec.h"
#include "job/render_job.h"

namespace fracaleido::cli {
namespace {

struct RenderOptions {
  job::RenderRequest request;
  std::string frames;
  int chunkIndex = -1, chunkSize = 0, start = -1, end = -1;
  std::string codec, preset;
  int crf = -1;
  CLI::Option *chunkIndexOption = nullptr, *chunkSizeOption = nullptr, *startOption = nullptr, *endOption = nullptr,
              *codecOption = nullptr, *presetOption = nullptr, *crfOption = nullptr;
  std::string resolution;
  bool resume = false;
  bool overwrite = false;
  DeviceOptions device;
  CLI::Option* framesOption = nullptr;
  SetOptions set;
};

std::string clock(double seconds) {
  const long total = std::lround(seconds);
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  return text;
}

// Seconds per frame once running: the first frame also paid for the device and the shaders.
double steadySecondsPerFrame(const job::FrameProgress& p, double firstFrameSeconds) {
  if (p.done < 2) return p.frameSeconds;
  return (p.elapsedSeconds - firstFrameSeconds) / (p.done - 1);
}

// On a terminal: one line on stderr, redrawn per frame. Otherwise (a log, a farm's output
// file): one line per finished frame on stdout.
class Progress {
 public:
  Progress() : terminal_(::isatty(STDERR_FILENO) != 0) {}

  void frameDone(const job::FrameProgress& p) {
    if (p.done == 1) firstFrameSeconds_ = p.frameSeconds;
    if (!terminal_) {
      // What the frame cost the device, and the job's pace so far: writing overlaps rendering, so
      // the gap between two finished frames says neither.
      std::printf("frame %d done (%d/%d) render %.3f s, %.2f frames/s\n", p.frame, p.done, p.total, p.renderSeconds,
                  p.elapsedSeconds > 0 ? p.done / p.elapsedSeconds : 0.0);
      std::fflush(stdout);
      return;
    }
    constexpr int kWidth = 30;
    const int filled = p.done * kWidth / p.total;
    const double perFrame = steadySecondsPerFrame(p, firstFrameSeconds_);
    std::string bar(static_cast<size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r[%s] frame %d (%d/%d) %.2f fps ETA %s  ", bar.c_str(), p.frame, p.done, p.total,
                 perFrame > 0 ? 1 / perFrame : 0.0, clock(perFrame * (p.total - p.done)).c_str());
    if (p.done == p.total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool terminal_;
  double firstFrameSeconds_ = 0;
};

bool environmentFlag(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && std::string(value) == "1";
}

// FRACALEIDO_TIMINGS=1: one JSON line for benchmarks (tools/bench/overlap) after the summary.
void printTimings(const job::RenderResult& result, bool writeInline) {
  std::printf(
      "timings {\"frames\": %d, \"render_s\": %.4f, \"write_s\": %.4f, \"output_cpu_s\": %.4f, "
      "\"frames_s\": %.4f, \"stall_s\": %.4f, \"tail_s\": %.4f, \"total_s\": %.4f, \"write_inline\": %s}\n",
      result.written, result.renderSeconds, result.writeSeconds, result.outputCpuSeconds, result.framesSeconds,
      result.stallSeconds, result.tailSeconds, result.totalSeconds, writeInline ? "true" : "false");
}

int runRender(RenderOptions& options) {
  job::RenderRequest& request = options.request;
  request.writeInline = environmentFlag("FRACALEIDO_WRITE_INLINE");
  if (options.resume && options.overwrite) throw UsageError("--resume", "give --resume or --overwrite, not both");
  request.existing = options.resume      ? job::ExistingFrames::Resume
                     : options.overwrite ? job::ExistingFrames::Overwrite
                                         : job::ExistingFrames::Refuse;
  if (options.framesOption->count() > 0) request.frames = options.frames;
  if ((options.chunkIndexOption->count() > 0) != (options.chunkSizeOption->count() > 0))
    throw UsageError("--chunk-index", "give --chunk-index and --chunk-size together");
  if (options.chunkIndexOption->count() > 0) request.chunk = job::FrameChunk{options.chunkIndex, options.chunkSize};
  if (options.startOption->count() > 0) request.start = options.start;
  if (options.endOption->count() > 0) request.end = options.end;
  if (options.codecOption->count() > 0) request.video.codec = options.codec;
  if (options.presetOption->count() > 0) request.video.preset = options.preset;
  if (options.crfOption->count() > 0) request.video.crf = options.crf;
  if (!options.resolution.empty()) request.resolution = parseResolution(options.resolution);
  request.device = {options.device.device, options.device.validation};
  request.overrides = options.set.overrides();

  Progress progress;
  job::RenderCallbacks callbacks;
  callbacks.warning = [](const std::string& text) { std::fprintf(stderr, "%s\n", text.c_str()); };
  callbacks.started = [&request](const job::RenderPlan& plan) {
    if (plan.removedTemporaries > 0)
      std::printf("removed %d leftover temporary file%s\n", plan.removedTemporaries,
                  plan.removedTemporaries == 1 ? "" : "s");
    const std::string skipped = plan.skipped > 0 ? ", " + std::to_string(plan.skipped) + " already there" : "";
    if (plan.frames.empty())
      std::printf("nothing to render: all %d frames of %s are there\n", plan.skipped, request.output.c_str());
    else
      std::printf("rendering %zu frame%s (%s) of %s at %dx%d%s\n", plan.frames.size(),
                  plan.frames.size() == 1 ? "" : "s", job::describeFrames(plan.frames).c_str(), request.output.c_str(),
                  plan.resolution.x, plan.resolution.y, skipped.c_str());
    std::fflush(stdout);
  };
  callbacks.frameDone = [&progress](const job::FrameProgress& p) { progress.frameDone(p); };

  const job::RenderResult result = job::renderSequence(request, callbacks);
  if (result.stoppedBySignal) dieAfterStopSignal(result.stoppedBySignal, result.written, "frame");
  if (result.written > 0)
    std::printf("wrote %d frame%s in %.2f s (%.2f s per frame; rendering %.2f s, writing %.2f s alongside)\n",
                result.written, result.written == 1 ? "" : "s", result.totalSeconds,
                result.totalSeconds / result.written, result.renderSeconds, result.writeSeconds);
  if (environmentFlag("FRACALEIDO_TIMINGS")) printTimings(result, request.writeInline);
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render", "Render a timeline's frames to an image sequence or a video");
  command->add_option("timeline", options->request.timeline, "Timeline YAML file")->required();
  command
      ->add_option("-o,--output", options->request.output,
                   "Image sequence: 'out/f_####.exr' (#### = zero-padded frame number) or 'out/f_%04d.png'; "
                   "or a video: film.mp4 (H.264), film.mov (ProRes), film.mkv (FFV1)")
      ->required();
  options->framesOption = command->add_option("--frames", options->frames,
                                              "Frames to render: 12, 0-47, 0-239:10 or 1,5,10-20 (default all)");
  options->chunkIndexOption =
      command->add_option("--chunk-index", options->chunkIndex,
                          "With --chunk-size: render frames I*K .. I*K+K-1 (e.g. $SLURM_ARRAY_TASK_ID)");
  options->chunkSizeOption = command->add_option("--chunk-size", options->chunkSize, "Frames per chunk (K)");
  options->startOption = command->add_option("--start", options->start, "First frame to render");
  options->endOption = command->add_option("--end", options->end, "Last frame to render (clamped to the timeline)");
  options->codecOption =
      command->add_option("--codec", options->codec, "Video codec: h264, prores_hq, prores_4444, ffv1");
  options->crfOption = command->add_option("--crf", options->crf, "H.264 quality, 0 (lossless) .. 51 (default 18)");
  options->presetOption = command->add_option("--preset", options->preset, "H.264 preset, ultrafast .. placebo");
  addSetOption(*command, options->set);
  addShutterOption(*command, options->set);
  addFpsOption(*command, options->set);
  command->add_flag("--resume", options->resume, "Render only the frames not in the folder yet");
  command->add_flag("--overwrite", options->overwrite, "Replace frames already in the folder");
  command->add_option("--resolution", options->resolution, "Override the timeline's resolution, WIDTHxHEIGHT");
  addDeviceOptions(*command, options->device);
  addColorOptions(*command, options->request.color);
  addBitDepthOption(*command, options->request.displayBits);
  return {command, [options] { return runRender(*options); }};
}

}  // namespace fracaleido::cli
