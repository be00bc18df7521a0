#include <cstdio>
#include <memory>

#include "commands/command.h"
#include "core/errors.h"
#include "job/eval_job.h"
#include "job/still_job.h"

namespace fracaleido::cli {
namespace {

struct EvalOptions {
  std::string timeline;
  std::string time;
  int frame = -1;
  std::string frames;
  CLI::Option* timeOption = nullptr;
  CLI::Option* frameOption = nullptr;
  CLI::Option* framesOption = nullptr;
};

int runEval(const EvalOptions& options) {
  const bool timeGiven = options.timeOption->count() > 0, frameGiven = options.frameOption->count() > 0,
             framesGiven = options.framesOption->count() > 0;
  if (timeGiven + frameGiven + framesGiven != 1)
    throw UsageError("eval", "give exactly one of --time, --frame or --frames");
  job::EvalRequest request;
  request.timeline = options.timeline;
  if (framesGiven) {
    request.frames = options.frames;
  } else if (timeGiven) {
    request.timeSeconds = job::parseTimeFlag(options.time);
    if (!request.timeSeconds)
      throw UsageError("--time", "expected seconds such as 2.5s or 2.5 (not negative), got '" + options.time + "'");
  } else {
    if (options.frame < 0) throw UsageError("--frame", "must not be negative, got " + std::to_string(options.frame));
    request.frame = options.frame;
  }
  std::fputs(job::evaluateTimelineFile(request).c_str(), stdout);
  return 0;
}

}  // namespace

Command addEvalCommand(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand("eval", "Print a timeline's values at one time as JSON");
  command->add_option("timeline", options->timeline, "Timeline YAML file")->required();
  options->timeOption = command->add_option("--time", options->time, "Time: seconds, e.g. 2.5s (exact, no snapping)");
  options->frameOption = command->add_option("--frame", options->frame, "Frame (time = frame / fps)");
  options->framesOption =
      command->add_option("--frames", options->frames, "Frames, e.g. 0-47 or 0-239:10: a JSON array, one per frame");
  options->timeOption->excludes(options->frameOption);
  options->framesOption->excludes(options->timeOption)->excludes(options->frameOption);
  return {command, [options] { return runEval(*options); }};
}

}  // namespace fracaleido::cli
