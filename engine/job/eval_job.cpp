#include "job/eval_job.h"

#include "core/errors.h"
#include "job/frame_spec.h"
#include "job/time_flag.h"
#include "timeline/timeline.h"

namespace fracaleido::job {

std::string evaluateTimelineFile(const EvalRequest& request) {
  const timeline::Timeline timeline = timeline::loadTimelineFile(request.timeline, request.overrides);
  if (request.frames) {
    std::string out = "[\n";
    const std::vector<int> frames = parseFrameSpec(*request.frames, timeline::frameCount(timeline));
    for (size_t i = 0; i < frames.size(); ++i) {
      std::string json = timeline::evaluatedJson(timeline, timeline::frameTime(timeline, frames[i]));
      json.pop_back();  // its newline: the separator comes first
      out += json + (i + 1 < frames.size() ? ",\n" : "\n");
    }
    return out + "]\n";
  }
  double t = request.timeSeconds.value_or(0);
  if (request.timeSeconds) checkTimeFlag(timeline, t);
  if (request.frame) {
    const int last = timeline::frameCount(timeline) - 1;
    if (*request.frame > last)
      throw UsageError("--frame", "frame " + std::to_string(*request.frame) +
                                      " is past the last frame of the timeline (" + std::to_string(last) + ")");
    t = timeline::frameTime(timeline, *request.frame);
  }
  return timeline::evaluatedJson(timeline, t);
}

}  // namespace fracaleido::job
