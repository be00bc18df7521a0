#include <cstdio>
#include <memory>

#include "commands/command.h"
#include "core/errors.h"
#include "job/still_job.h"

namespace fracaleido::cli {
namespace {

struct StillOptions {
  std::string timeline;
  std::string time;
  int frame = -1;
  std::string output;
  std::string resolution;
  DeviceOptions device;
  job::ColorRequest color;
  int bitDepth = 0;
  CLI::Option* timeOption = nullptr;
  CLI::Option* frameOption = nullptr;
};

int runStill(const StillOptions& options) {
  const bool timeGiven = options.timeOption->count() > 0, frameGiven = options.frameOption->count() > 0;
  if (frameGiven == timeGiven) throw UsageError("still", "give exactly one of --time or --frame");
  job::StillRequest request;
  request.timeline = options.timeline;
  request.output = options.output;
  request.device = {options.device.device, options.device.validation};
  request.color = options.color;
  request.displayBits = options.bitDepth;
  if (timeGiven) {
    request.timeSeconds = job::parseTimeFlag(options.time);
    if (!request.timeSeconds)
      throw UsageError("--time", "expected seconds such as 2.5s or 2.5 (not negative), got '" + options.time + "'");
  } else {
    if (options.frame < 0) throw UsageError("--frame", "must not be negative, got " + std::to_string(options.frame));
    request.frame = options.frame;
  }
  if (!options.resolution.empty()) request.resolution = parseResolution(options.resolution);
  const job::StillResult result = job::renderStill(request);
  std::printf("wrote %s (%dx%d, frame %d, t=%g s) in %.2f s (render %.2f s)\n", options.output.c_str(),
              result.resolution.x, result.resolution.y, result.frame, result.timeSeconds, result.totalSeconds,
              result.renderSeconds);
  return 0;
}

}  // namespace

Command addStillCommand(CLI::App& app) {
  auto options = std::make_shared<StillOptions>();
  CLI::App* command = app.add_subcommand("still", "Render one frame of a timeline to an image");
  command->add_option("timeline", options->timeline, "Timeline YAML file")->required();
  options->timeOption =
      command->add_option("--time", options->time, "Time to render: seconds, e.g. 2.5s (exact, no snapping)");
  options->frameOption = command->add_option("--frame", options->frame, "Frame to render (time = frame / fps)");
  options->timeOption->excludes(options->frameOption);
  command->add_option("-o,--output", options->output, "Output image: .exr (scene-linear + AOVs), .png, .tif, .jpg")
      ->required();
  command->add_option("--resolution", options->resolution, "Override the timeline's resolution, WIDTHxHEIGHT");
  addDeviceOptions(*command, options->device);
  addColorOptions(*command, options->color);
  addBitDepthOption(*command, options->bitDepth);
  return {command, [options] { return runStill(*options); }};
}

}  // namespace fracaleido::cli
