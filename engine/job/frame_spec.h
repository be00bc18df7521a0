#pragma once
// `--frames SPEC`: which frames of a timeline to render.
//   12          one frame
//   0-47        a range, both ends included
//   0-239:10    every 10th frame of a range (0, 10, ..., 230)
//   1,5,10-20   any mix of those, separated by commas (spaces after a comma are fine)
// Frames are numbered from 0 (frame f shows time f / fps).
#include <string>
#include <vector>

namespace fracaleido::job {

// The frames SPEC names, sorted, each once. UsageError("--frames", ...) for a malformed spec
// or a frame past the last one (frameCount - 1).
std::vector<int> parseFrameSpec(const std::string& spec, int frameCount);

// "0-47", "0-230:10" or "1,5,10-20": the frames as short as they go, for messages.
std::string describeFrames(const std::vector<int>& frames);

}  // namespace fracaleido::job
