#pragma once
// Which frames a job renders into files that may already be there: the rules `render` and
// `sweep` share. A folder that already holds some of the frames asked for is refused unless
// --resume (render only the missing ones) or --overwrite (render them all) says what to do;
// either way the temporary files a killed run left for the frames about to be rendered are
// removed first (docs/cli.md).
#include <filesystem>
#include <string>
#include <vector>

#include "output/frame_pattern.h"

namespace fracaleido::job {

// The frames of `asked` that are not in `there` (both sorted): what --resume renders.
std::vector<int> framesMissing(const std::vector<int>& asked, const std::vector<int>& there);

// UsageError on -o: "'FOLDER' already holds WHAT (LIST): give --resume to render only the
// missing ONES, or --overwrite to replace them".
[[noreturn]] void refuseExisting(const std::filesystem::path& folder, const std::string& what,
                                 const std::vector<int>& there, const std::string& ones);

// Removes the temporary files a killed run left for `frames` of `pattern`; the other frames'
// stay, since another job (a farm node) may be writing them right now. Returns how many went.
int removeLeftovers(const output::FramePattern& pattern, const std::vector<int>& frames);

}  // namespace fracaleido::job
