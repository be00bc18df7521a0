#pragma once
// Jobs: what the command line asks for, in engine terms. Each throws InputError/UsageError
// for bad input (found before anything is written) and Failure when the work fails.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "job/color_setup.h"
#include "timeline/overrides.h"

namespace fracaleido::job {

struct DeviceChoice {
  std::string device;       // "" = automatic (a discrete GPU if present, otherwise lavapipe)
  bool validation = false;  // the Vulkan validation layer (also FRACALEIDO_VULKAN_VALIDATION=1)
};

struct StillRequest {
  std::filesystem::path timeline;
  std::vector<timeline::Override> overrides;  // --set, in order
  std::optional<double> timeSeconds;          // exactly one of timeSeconds / frame
  std::optional<int> frame;
  std::filesystem::path output;
  std::optional<glm::ivec2> resolution;  // --resolution overrides output.resolution
  DeviceChoice device;
  ColorRequest color;   // --ocio, --display, --view, --look
  int displayBits = 0;  // --bit-depth for PNG/TIFF; 0: the format's own
};

struct StillResult {
  glm::ivec2 resolution{0, 0};
  double timeSeconds = 0;
  int frame = 0;
  double renderSeconds = 0;           // device work, from the first dispatch to the read-back
  double totalSeconds = 0;            // including device start, shader compile and writing the file
  std::vector<std::string> warnings;  // the timeline's (timeline::Timeline::warnings), for stderr
};

StillResult renderStill(const StillRequest& request);

struct ValidationSummary {
  int frames = 0;
  int operators = 0;
  double durationSeconds = 0;
  std::vector<std::string> warnings;  // path safety (timeline::cameraPathWarnings): stop nothing
};

// Loads the timeline (with overrides, --set), evaluates it at every frame and checks the camera path.
ValidationSummary validateTimelineFile(const std::filesystem::path& timeline,
                                       std::span<const timeline::Override> overrides = {});

// Parses a --time value: "2.5s" or "2.5" seconds; nullopt when malformed or negative.
std::optional<double> parseTimeFlag(const std::string& text);

// "0: llvmpipe (LLVM 15.0.6, 256 bits) [cpu, Vulkan 1.3.230, llvmpipe] (default)" lines.
std::vector<std::string> describeDevices();

}  // namespace fracaleido::job
