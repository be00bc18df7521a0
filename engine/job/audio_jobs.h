#pragma once
// `fracaleido audio` (the envelopes as a picture) and `fracaleido bake-audio` (the drives as
// keys): docs/audio.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "timeline/overrides.h"

namespace fracaleido::job {

struct AudioPlotRequest {
  std::filesystem::path timeline;
  std::vector<timeline::Override> overrides;
  std::filesystem::path output;       // .png, .tif, .jpg; replaced atomically
  std::optional<std::string> frames;  // --frames: the span from its first to its last frame; all by default
  int width = 1200;
};

struct AudioPlotResult {
  int lanes = 0;
  int firstFrame = 0, lastFrame = 0;
};

// InputError for the timeline (and when it has no audio or no drive), UsageError for the flags.
AudioPlotResult plotAudioDrives(const AudioPlotRequest& request);

struct BakeAudioRequest {
  std::filesystem::path timeline;
  std::vector<timeline::Override> overrides;
  std::filesystem::path output;  // refused when it exists, unless overwrite
  bool overwrite = false;
};

struct BakeAudioResult {
  int drives = 0;
  int frames = 0;
};

BakeAudioResult bakeAudioFile(const BakeAudioRequest& request);

}  // namespace fracaleido::job
