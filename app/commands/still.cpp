#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "commands/command.h"
#include "core/errors.h"
#include "job/still_job.h"
#include "output/image_format.h"

namespace fracaleido::cli {
namespace {

struct StillOptions {
  std::string timeline;
  TimeOrFrame when;
  std::string output;
  std::string resolution;
  DeviceOptions device;
  job::ColorRequest color;
  int bitDepth = 0;
  SetOptions set;
  bool overwrite = false;
};

int runStill(const StillOptions& options) {
  if (options.when.frameGiven() == options.when.timeGiven())
    throw UsageError("still", "give exactly one of --time or --frame");
  job::StillRequest request;
  request.timeline = options.timeline;
  request.overrides = options.set.overrides();
  request.output = options.output;
  request.device = {options.device.device, options.device.validation};
  request.color = options.color;
  request.displayBits = options.bitDepth;
  options.when.resolve(request.timeSeconds, request.frame);
  if (!options.resolution.empty()) request.resolution = parseResolution(options.resolution);
  // A still replaces its file (the authoring loop renders the same name again and again), but
  // says so unless --overwrite asked for it: every other command refuses to replace.
  std::error_code error;
  const bool replacing = std::filesystem::exists(options.output, error);
  const job::StillResult result = job::renderStill(request);
  for (const std::string& warning : result.warnings) std::fprintf(stderr, "%s\n", warning.c_str());
  if (replacing && !options.overwrite)
    std::fprintf(stderr, "fracaleido: replaced the existing %s (--overwrite says you meant to)\n",
                 options.output.c_str());
  std::printf("wrote %s (%dx%d, frame %d, t=%g s) in %.2f s (render %.2f s)\n", options.output.c_str(),
              result.resolution.x, result.resolution.y, result.frame, result.timeSeconds, result.totalSeconds,
              result.renderSeconds);
  // FRACALEIDO_TIMINGS=1: one JSON line for benchmarks.
  if (const char* timings = std::getenv("FRACALEIDO_TIMINGS"); timings && std::string(timings) == "1")
    std::printf("timings {\"total_s\": %.4f, \"render_s\": %.4f}\n", result.totalSeconds, result.renderSeconds);
  return 0;
}

}  // namespace

Command addStillCommand(CLI::App& app) {
  auto options = std::make_shared<StillOptions>();
  CLI::App* command = app.add_subcommand("still", "Render one frame of a timeline to an image");
  command->add_option("timeline", options->timeline, "Timeline YAML file")->required();
  addTimeOrFrameOptions(*command, options->when, "Time to render");
  command->footer("Give exactly one of --time and --frame.");
  addSetOption(*command, options->set);
  addShutterOption(*command, options->set);
  command
      ->add_option("-o,--output", options->output,
                   "Output image: " + output::supportedImageExtensions() +
                       " (EXR scene-linear with AOVs, the others display-referred)")
      ->required();
  command->add_option("--resolution", options->resolution, "Override the timeline's resolution, WIDTHxHEIGHT");
  addDeviceOptions(*command, options->device);
  addColorOptions(*command, options->color);
  addBitDepthOption(*command, options->bitDepth);
  command->add_flag("--overwrite", options->overwrite,
                    "Replace the file without a note on stderr (a still replaces its file either way)");
  return {command, [options] { return runStill(*options); }};
}

}  // namespace fracaleido::cli
