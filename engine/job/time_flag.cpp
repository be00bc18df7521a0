#include "job/time_flag.h"

#include <string>

#include "core/errors.h"
#include "timeline/text.h"

namespace fracaleido::job {

void checkTimeFlag(const timeline::Timeline& timeline, double timeSeconds) {
  if (!timeline::isPastTheLastFrame(timeline, timeSeconds)) return;
  const int last = timeline::frameCount(timeline) - 1;
  throw UsageError("--time", timeline::detail::formatSeconds(timeSeconds) +
                                 " is past the last frame of the timeline (frame " + std::to_string(last) + ", at " +
                                 timeline::detail::formatSeconds(timeline::frameTime(timeline, last)) + ")");
}

}  // namespace fracaleido::job
