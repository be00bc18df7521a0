#pragma once
// `fracaleido eval T.yaml (--time T | --frame F | --frames SPEC)`: a timeline's values at one
// time as JSON that mirrors the timeline (timeline::evaluatedJson), to check a timeline without
// rendering; with --frames, a JSON array of them, one per frame (what tools/plot-interpolations
// samples curves with).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "timeline/overrides.h"

namespace fracaleido::job {

struct EvalRequest {
  std::filesystem::path timeline;
  std::optional<double> timeSeconds;  // exactly one of timeSeconds / frame / frames
  std::optional<int> frame;
  std::optional<std::string> frames;          // a frame spec (job/frame_spec.h)
  std::vector<timeline::Override> overrides;  // --set, in order
};

// The JSON text. UsageError("--frame", ...) for a frame past the last one, ("--frames", ...) for
// a bad spec; InputError for a timeline error, including one at a time asked for.
std::string evaluateTimelineFile(const EvalRequest& request);

}  // namespace fracaleido::job
