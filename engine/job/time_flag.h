#pragma once
// `--time T` of still and eval, checked against the timeline as `--frame` is.
#include "timeline/timeline.h"

namespace fracaleido::job {

// UsageError("--time", ...) for a time past the last frame (timeline::isPastTheLastFrame), as
// `--frame` refuses a frame past it.
void checkTimeFlag(const timeline::Timeline& timeline, double timeSeconds);

}  // namespace fracaleido::job
