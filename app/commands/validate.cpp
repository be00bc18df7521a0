#include <cstdio>
#include <memory>

#include "commands/command.h"
#include "job/still_job.h"

namespace fracaleido::cli {

Command addValidateCommand(CLI::App& app) {
  auto timeline = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("validate", "Check a timeline without rendering");
  command->add_option("timeline", *timeline, "Timeline YAML file")->required();
  return {command, [timeline] {
            const job::ValidationSummary summary = job::validateTimelineFile(*timeline);
            for (const std::string& warning : summary.warnings) std::fprintf(stderr, "%s\n", warning.c_str());
            std::printf("%s: ok (%d frame%s, %g s, %d operator%s)\n", timeline->c_str(), summary.frames,
                        summary.frames == 1 ? "" : "s", summary.durationSeconds, summary.operators,
                        summary.operators == 1 ? "" : "s");
            return 0;
          }};
}

}  // namespace fracaleido::cli
