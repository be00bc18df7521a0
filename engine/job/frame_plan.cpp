#include "job/frame_plan.h"

#include <algorithm>
#include <iterator>
#include <system_error>

#include "core/errors.h"
#include "job/frame_spec.h"

namespace fracaleido::job {

std::vector<int> framesMissing(const std::vector<int>& asked, const std::vector<int>& there) {
  std::vector<int> missing;
  std::set_difference(asked.begin(), asked.end(), there.begin(), there.end(), std::back_inserter(missing));
  return missing;
}

void refuseExisting(const std::filesystem::path& folder, const std::string& what, const std::vector<int>& there,
                    const std::string& ones) {
  throw UsageError("-o", "'" + folder.string() + "' already holds " + what + " (" + describeFrames(there) +
                             "): give --resume to render only the missing " + ones +
                             ", or --overwrite to replace them");
}

int removeLeftovers(const output::FramePattern& pattern, const std::vector<int>& frames) {
  int removed = 0;
  for (const std::filesystem::path& leftover : pattern.leftoverTemporaries(frames)) {
    std::error_code ec;
    if (std::filesystem::remove(leftover, ec)) ++removed;
  }
  return removed;
}

}  // namespace fracaleido::job
