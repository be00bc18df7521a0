#include <cstdio>

#include "commands/command.h"
#include "job/still_job.h"

namespace fracaleido::cli {

Command addDevicesCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand("devices", "List the Vulkan devices Fracaleido can render on");
  return {command, [] {
            for (const std::string& line : job::describeDevices()) std::printf("%s\n", line.c_str());
            return 0;
          }};
}

}  // namespace fracaleido::cli
