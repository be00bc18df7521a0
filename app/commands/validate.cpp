#include <cstdio>
#include <memory>

#include "commands/command.h"
#include "job/still_job.h"

namespace fracaleido::cli {
namespace {

struct ValidateOptions {
  std::string timeline;
  SetOptions set;
};

}  // namespace

Command addValidateCommand(CLI::App& app) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* command = app.add_subcommand("validate", "Check a timeline without rendering");
  command->add_option("timeline", options->timeline, "Timeline YAML file")->required();
  addSetOption(*command, options->set);
  return {command, [options] {
            const job::ValidationSummary summary =
                job::validateTimelineFile(options->timeline, options->set.overrides());
            for (const std::string& warning : summary.warnings) std::fprintf(stderr, "%s\n", warning.c_str());
            std::printf("%s: ok (%d frame%s, %g s, %d operator%s)\n", options->timeline.c_str(), summary.frames,
                        summary.frames == 1 ? "" : "s", summary.durationSeconds, summary.operators,
                        summary.operators == 1 ? "" : "s");
            return 0;
          }};
}

}  // namespace fracaleido::cli
