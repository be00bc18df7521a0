#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "commands/command.h"
#include "core/errors.h"
#include "job/frame_spec.h"
#include "job/sweep_job.h"

namespace fracaleido::cli {
namespace {

struct SweepOptions {
  std::string sweepFile;
  std::string output;
  std::string shard;
  std::string resolution;
  std::string font;
  bool resume = false;
  bool overwrite = false;
  SetOptions set;
  DeviceOptions device;
  job::ColorRequest color;
  CLI::Option* fontOption = nullptr;
};

// Not a terminal (a log, a farm's output file): one line per finished variant on stdout, like
// render's frame lines. On a terminal: one line on stderr, redrawn.
void reportVariant(const job::VariantProgress& p, bool terminal) {
  if (!terminal) {
    std::printf("variant %d done (%d/%d) %.2f s\n", p.index, p.done, p.total, p.variantSeconds);
    std::fflush(stdout);
    return;
  }
  std::fprintf(stderr, "\rvariant %d done (%d/%d), %.1f s so far  ", p.index, p.done, p.total, p.elapsedSeconds);
  if (p.done == p.total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

int runSweep(const SweepOptions& options) {
  if (options.resume && options.overwrite) throw UsageError("--resume", "give --resume or --overwrite, not both");
  job::SweepRequest request;
  request.sweepFile = options.sweepFile;
  request.outputFolder = options.output;
  request.overrides = options.set.overrides();
  request.existing = options.resume      ? job::ExistingFrames::Resume
                     : options.overwrite ? job::ExistingFrames::Overwrite
                                         : job::ExistingFrames::Refuse;
  if (!options.shard.empty()) request.shard = job::parseShard(options.shard);
  if (!options.resolution.empty()) request.resolution = parseResolution(options.resolution);
  if (options.fontOption->count() > 0) request.font = options.font;
  request.device = {options.device.device, options.device.validation};
  request.color = options.color;

  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  job::SweepCallbacks callbacks;
  callbacks.warning = [](const std::string& text) { std::fprintf(stderr, "%s\n", text.c_str()); };
  callbacks.started = [&](const job::SweepPlan& plan) {
    if (plan.removedTemporaries > 0)
      std::printf("removed %d leftover temporary file%s\n", plan.removedTemporaries,
                  plan.removedTemporaries == 1 ? "" : "s");
    const std::string skipped = plan.skipped > 0 ? ", " + std::to_string(plan.skipped) + " already there" : "";
    const std::string clips =
        plan.framesPerVariant > 1 ? ", clips of " + std::to_string(plan.framesPerVariant) + " frames" : "";
    if (plan.toRender.empty())
      std::printf("nothing to render in %s%s\n", options.output.c_str(), skipped.c_str());
    else
      std::printf("rendering %zu of %d variant%s (%s) into %s at %dx%d%s%s\n", plan.toRender.size(), plan.variants,
                  plan.variants == 1 ? "" : "s", job::describeFrames(plan.toRender).c_str(), options.output.c_str(),
                  plan.resolution.x, plan.resolution.y, clips.c_str(), skipped.c_str());
    std::fflush(stdout);
  };
  callbacks.variantDone = [terminal](const job::VariantProgress& p) { reportVariant(p, terminal); };

  const job::SweepResult result = job::runSweep(request, callbacks);
  if (result.stoppedBySignal) dieAfterStopSignal(result.stoppedBySignal, result.written, "variant");
  if (result.written > 0)
    std::printf("wrote %d variant%s in %.2f s\n", result.written, result.written == 1 ? "" : "s", result.totalSeconds);
  if (result.contactSheet)
    std::printf("wrote %s\n", result.contactSheet->string().c_str());
  else
    std::printf("contact sheet: waiting for %d variant%s (other shards)\n", result.missing,
                result.missing == 1 ? "" : "s");
  return 0;
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* command =
      app.add_subcommand("sweep", "Render the variants of a sweep file, with a manifest and a contact sheet");
  command->add_option("sweep", options->sweepFile, "Sweep YAML file (docs/sweeps.md)")->required();
  command->add_option("-o,--output", options->output, "Output folder (created if missing)")->required();
  command->add_flag("--resume", options->resume, "Render only the variants (and clip frames) not in the folder yet");
  command->add_flag("--overwrite", options->overwrite, "Replace variants already in the folder");
  command->add_option("--shard", options->shard,
                      "I/N: render the variants whose index % N == I (0-based), e.g. $SLURM_ARRAY_TASK_ID/N");
  command->add_option("--resolution", options->resolution, "Override the resolution of every variant, WIDTHxHEIGHT");
  options->fontOption =
      command->add_option("--font", options->font, "TrueType font for the contact sheet's labels (default DejaVuSans)");
  addSetOption(*command, options->set);
  addDeviceOptions(*command, options->device);
  addColorOptions(*command, options->color);
  return {command, [options] { return runSweep(*options); }};
}

}  // namespace fracaleido::cli
