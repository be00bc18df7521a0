#include <charconv>
#include <cstdio>

#include "commands/command.h"
#include "core/errors.h"
#include "job/still_job.h"
#include "job/stop_signals.h"

namespace fracaleido::cli {

void addDeviceOptions(CLI::App& command, DeviceOptions& options) {
  command.add_option("--device", options.device, "Vulkan device: an index or part of a name (see `devices`)");
  command.add_flag("--vulkan-validation", options.validation, "Enable the Vulkan validation layer");
}

void addColorOptions(CLI::App& command, job::ColorRequest& options) {
  command.add_option("--ocio", options.ocio,
                     "OCIO config file (or 'builtin'); beats color_management.config and $OCIO");
  command.add_option("--display", options.display, "OCIO display for display-referred output (see `colors`)");
  command.add_option("--view", options.view, "OCIO view of that display (see `colors`)");
  command.add_option("--look", options.look, "OCIO look applied before the view (see `colors`)");
}

void addBitDepthOption(CLI::App& command, int& bits) {
  command.add_option("--bit-depth", bits, "Bits per channel of PNG (8 or 16, default 8) and TIFF (default 16)")
      ->check(CLI::IsMember({8, 16}));
}

void addTimeOrFrameOptions(CLI::App& command, TimeOrFrame& options, const std::string& what) {
  options.timeOption = command.add_option("--time", options.time, what + ": seconds, e.g. 2.5s (exact, no snapping)");
  options.frameOption = command.add_option("--frame", options.frame, what + " by frame (time = frame / fps)");
  options.timeOption->excludes(options.frameOption);
}

void TimeOrFrame::resolve(std::optional<double>& timeSeconds, std::optional<int>& frameNumber) const {
  if (timeGiven()) {
    timeSeconds = job::parseTimeFlag(time);
    if (!timeSeconds)
      throw UsageError("--time", "expected seconds such as 2.5s or 2.5 (not negative), got '" + time + "'");
  } else if (frameGiven()) {
    if (frame < 0) throw UsageError("--frame", "must not be negative, got " + std::to_string(frame));
    frameNumber = frame;
  }
}

void addSetOption(CLI::App& command, SetOptions& options) {
  // One value per --set, so `--set a=1 T.yaml` leaves T.yaml to the positional argument.
  command
      .add_option("--set", options.arguments,
                  "Override a timeline value, PATH=VALUE as `eval` names it: fractal.scale=2.1, "
                  "camera.position=[1,2,3] (repeatable; a later one wins)")
      ->type_size(1)
      ->allow_extra_args(false);
}

void addShutterOption(CLI::App& command, SetOptions& options) {
  command.add_option("--shutter", options.shutter,
                     "Motion blur: the fraction of the frame interval the shutter is open, 0..1 (0.5 a 180-degree "
                     "shutter), centred on each frame's time; render.shutter for this run");
}

void addFpsOption(CLI::App& command, SetOptions& options) {
  command.add_option("--fps", options.fps,
                     "Frames per second: output.fps for this run (a duration keeps its length in seconds)");
}

std::vector<timeline::Override> SetOptions::overrides() const {
  std::vector<timeline::Override> result;
  for (const std::string& argument : arguments) result.push_back(timeline::parseOverride(argument));
  if (!shutter.empty()) result.push_back({"render.shutter", shutter, "--shutter " + shutter});
  if (!fps.empty()) result.push_back({"output.fps", fps, "--fps " + fps});
  return result;
}

glm::ivec2 parseResolution(const std::string& text) {
  const auto parseSide = [](std::string_view side, int& value) {
    const auto [end, ec] = std::from_chars(side.data(), side.data() + side.size(), value);
    return ec == std::errc() && end == side.data() + side.size();
  };
  const size_t x = text.find('x');
  int w = 0, h = 0;
  if (x == std::string::npos || !parseSide(std::string_view(text).substr(0, x), w) ||
      !parseSide(std::string_view(text).substr(x + 1), h))
    throw UsageError("--resolution", "expected WIDTHxHEIGHT, e.g. 1280x720, got '" + text + "'");
  if (w < 1 || h < 1 || w > 16384 || h > 16384)
    throw UsageError("--resolution", "each side must be between 1 and 16384, got '" + text + "'");
  return {w, h};
}

void dieAfterStopSignal(int signal, int written, const char* noun) {
  std::fprintf(stderr, "fracaleido: stopped by signal %d after %d %s%s\n", signal, written, noun,
               written == 1 ? "" : "s");
  std::fflush(stdout);
  job::dieBy(signal);
}

}  // namespace fracaleido::cli
