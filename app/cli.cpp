#include "cli.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdio>
#include <iostream>

#include "core/errors.h"
#include "core/version.h"
#include "job/still_job.h"

namespace fracaleido::cli {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// "1280x720" -> (1280, 720); each side 1..16384.
glm::ivec2 parseResolution(const std::string& text) {
  const size_t x = text.find('x');
  int w = 0, h = 0;
  const auto parseSide = [](std::string_view side, int& value) {
    const auto [end, ec] = std::from_chars(side.data(), side.data() + side.size(), value);
    return ec == std::errc() && end == side.data() + side.size();
  };
  if (x == std::string::npos || !parseSide(std::string_view(text).substr(0, x), w) ||
      !parseSide(std::string_view(text).substr(x + 1), h))
    throw UsageError("--resolution", "expected WIDTHxHEIGHT, e.g. 1280x720, got '" + text + "'");
  if (w < 1 || h < 1 || w > 16384 || h > 16384)
    throw UsageError("--resolution", "each side must be between 1 and 16384, got '" + text + "'");
  return {w, h};
}

struct StillOptions {
  std::string timeline;
  std::string time;
  int frame = -1;
  std::string output;
  std::string resolution;
};

struct CommonDeviceOptions {
  std::string device;
  bool validation = false;
};

void addDeviceOptions(CLI::App& command, CommonDeviceOptions& options) {
  command.add_option("--device", options.device, "Vulkan device: an index or part of a name (see `devices`)");
  command.add_flag("--vulkan-validation", options.validation, "Enable the Vulkan validation layer");
}

int runStill(const StillOptions& options, const CommonDeviceOptions& device, bool frameGiven, bool timeGiven) {
  if (frameGiven == timeGiven) throw UsageError("still", "give exactly one of --time or --frame");
  job::StillRequest request;
  request.timeline = options.timeline;
  request.output = options.output;
  request.device = {device.device, device.validation};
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
  return kExitOk;
}

int runValidate(const std::string& timeline) {
  const job::ValidationSummary summary = job::validateTimelineFile(timeline);
  std::printf("%s: ok (%d frame%s, %g s, %d operator%s)\n", timeline.c_str(), summary.frames,
              summary.frames == 1 ? "" : "s", summary.durationSeconds, summary.operators,
              summary.operators == 1 ? "" : "s");
  return kExitOk;
}

int runDevices() {
  for (const std::string& line : job::describeDevices()) std::printf("%s\n", line.c_str());
  return kExitOk;
}

// Runs the chosen command; engine errors become messages and exit codes here, in one place.
template <class Command>
int guarded(Command&& command) {
  try {
    return command();
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const InternalError& e) {
    std::cerr << "fracaleido: " << e.what() << '\n';
    return kExitFailure;
  } catch (const Failure& e) {
    std::cerr << "fracaleido: error: " << e.what() << '\n';
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "fracaleido: internal error (please report this as a bug): " << e.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Fracaleido: keyframe animation of kaleidoscopic IFS fractals", "fracaleido"};
  app.set_version_flag("--version", std::string("fracaleido ") + kVersion);
  app.require_subcommand(1);

  StillOptions still;
  CommonDeviceOptions stillDevice;
  CLI::App* stillCommand = app.add_subcommand("still", "Render one frame of a timeline to an image");
  stillCommand->add_option("timeline", still.timeline, "Timeline YAML file")->required();
  CLI::Option* timeOption =
      stillCommand->add_option("--time", still.time, "Time to render: seconds, e.g. 2.5s (exact, no snapping)");
  CLI::Option* frameOption = stillCommand->add_option("--frame", still.frame, "Frame to render (time = frame / fps)");
  timeOption->excludes(frameOption);
  stillCommand->add_option("-o,--output", still.output, "Output image: .exr (scene-linear + AOVs), .png, .tif, .jpg")
      ->required();
  stillCommand->add_option("--resolution", still.resolution, "Override the timeline's resolution, WIDTHxHEIGHT");
  addDeviceOptions(*stillCommand, stillDevice);

  std::string validateTimeline;
  CLI::App* validateCommand = app.add_subcommand("validate", "Check a timeline without rendering");
  validateCommand->add_option("timeline", validateTimeline, "Timeline YAML file")->required();

  CLI::App* devicesCommand = app.add_subcommand("devices", "List the Vulkan devices Fracaleido can render on");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own usage errors are bad input too: exit 2, in our message format.
    std::cerr << "fracaleido: error: " << e.what() << "\n";
    std::cerr << "Run 'fracaleido --help' for usage.\n";
    return kExitBadInput;
  }

  if (stillCommand->parsed())
    return guarded([&] { return runStill(still, stillDevice, frameOption->count() > 0, timeOption->count() > 0); });
  if (validateCommand->parsed()) return guarded([&] { return runValidate(validateTimeline); });
  if (devicesCommand->parsed()) return guarded([&] { return runDevices(); });
  return kExitBadInput;
}

}  // namespace fracaleido::cli
