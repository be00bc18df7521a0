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
  TimeOrFrame when;
  std::string frames;
  CLI::Option* framesOption = nullptr;
  SetOptions set;
};

int runEval(const EvalOptions& options) {
  const bool framesGiven = options.framesOption->count() > 0;
  if (options.when.timeGiven() + options.when.frameGiven() + framesGiven != 1)
    throw UsageError("eval", "give exactly one of --time, --frame or --frames");
  job::EvalRequest request;
  request.timeline = options.timeline;
  request.overrides = options.set.overrides();
  if (framesGiven) {
    request.frames = options.frames;
  } else {
    options.when.resolve(request.timeSeconds, request.frame);
  }
  std::fputs(job::evaluateTimelineFile(request).c_str(), stdout);
  return 0;
}

}  // namespace

Command addEvalCommand(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand("eval", "Print a timeline's values at one time as JSON");
  command->add_option("timeline", options->timeline, "Timeline YAML file")->required();
  addTimeOrFrameOptions(*command, options->when, "Time");
  addSetOption(*command, options->set);
  options->framesOption =
      command->add_option("--frames", options->frames, "Frames, e.g. 0-47 or 0-239:10: a JSON array, one per frame");
  options->framesOption->excludes(options->when.timeOption)->excludes(options->when.frameOption);
  return {command, [options] { return runEval(*options); }};
}

}  // namespace fracaleido::cli
