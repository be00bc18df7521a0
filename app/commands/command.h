#pragma once
// One file per subcommand: each adds its options to the CLI11 app and returns the action to
// run when it was chosen. Actions throw the engine's error kinds; cli.cpp maps them to exit codes.
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "job/color_setup.h"
#include "timeline/overrides.h"

namespace fracaleido::cli {

// Runs the parsed command; returns the exit code (0 on success).
using Action = std::function<int()>;

struct Command {
  CLI::App* app = nullptr;  // the CLI11 subcommand, to ask whether it was parsed
  Action action;
};

Command addStillCommand(CLI::App& app);
Command addValidateCommand(CLI::App& app);
Command addDevicesCommand(CLI::App& app);
Command addColorsCommand(CLI::App& app);
Command addEncodeCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addEvalCommand(CLI::App& app);
Command addSweepCommand(CLI::App& app);
Command addPreviewCommand(CLI::App& app);
Command addAudioCommand(CLI::App& app);
Command addBakeAudioCommand(CLI::App& app);
// `export camera` (and the export commands to come): one Command per export subcommand.
std::vector<Command> addExportCommands(CLI::App& app);

// Shared option helpers.
struct DeviceOptions {
  std::string device;
  bool validation = false;
};
void addDeviceOptions(CLI::App& command, DeviceOptions& options);

// --ocio FILE, --display NAME, --view NAME, --look NAME, for every command with
// display-referred output (docs/color.md).
void addColorOptions(CLI::App& command, job::ColorRequest& options);
// --bit-depth 8|16 for PNG and TIFF.
void addBitDepthOption(CLI::App& command, int& bits);

// --time T | --frame F, as still and eval take them.
struct TimeOrFrame {
  std::string time;
  int frame = -1;
  CLI::Option* timeOption = nullptr;
  CLI::Option* frameOption = nullptr;

  bool timeGiven() const { return timeOption->count() > 0; }
  bool frameGiven() const { return frameOption->count() > 0; }
  // Fills exactly one of timeSeconds / frameNumber from the flag that was given; UsageError for
  // a malformed --time or a negative --frame. Which of them must be given is the caller's rule.
  void resolve(std::optional<double>& timeSeconds, std::optional<int>& frameNumber) const;
};
void addTimeOrFrameOptions(CLI::App& command, TimeOrFrame& options, const std::string& what);

// --set PATH=VALUE (repeatable) for every command that reads a timeline: values that replace
// the file's (timeline/overrides.h). Kept as text until the command runs, so a malformed one is
// a UsageError from the action, in the one place errors become exit codes.
struct SetOptions {
  std::vector<std::string> arguments;
  std::string shutter;  // --shutter, where the command has it: render.shutter, after every --set
  std::string fps;      // --fps of render: output.fps, after every --set
  std::vector<timeline::Override> overrides() const;  // in the order given
};
void addSetOption(CLI::App& command, SetOptions& options);
// --shutter FRACTION: render.shutter for this run (motion blur; docs/camera.md).
void addShutterOption(CLI::App& command, SetOptions& options);
// --fps N of render: output.fps for this run.
void addFpsOption(CLI::App& command, SetOptions& options);

// "1280x720" -> (1280, 720); each side 1..16384; UsageError("--resolution", ...) otherwise.
glm::ivec2 parseResolution(const std::string& text);

// After a job stopped by SIGTERM/SIGINT: says how many `noun`s ("frame", "variant") were
// written, then dies by the same signal, so a scheduler sees a kill, not a failure.
[[noreturn]] void dieAfterStopSignal(int signal, int written, const char* noun);

}  // namespace fracaleido::cli
