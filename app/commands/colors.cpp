#include <cstdio>
#include <memory>

#include "commands/command.h"
#include "job/color_setup.h"

namespace fracaleido::cli {
namespace {

struct ColorsOptions {
  job::ColorRequest color;  // only --ocio matters here
  std::string writeConfig;
};

int runColors(const ColorsOptions& options) {
  if (!options.writeConfig.empty()) {
    job::writeBuiltinColorConfig(options.writeConfig);
    std::printf("wrote %s (the built-in OCIO config)\n", options.writeConfig.c_str());
    return 0;
  }
  for (const std::string& line : job::describeColors(options.color)) std::printf("%s\n", line.c_str());
  return 0;
}

}  // namespace

Command addColorsCommand(CLI::App& app) {
  auto options = std::make_shared<ColorsOptions>();
  CLI::App* command = app.add_subcommand("colors", "List the OCIO config's colour spaces, displays, views and looks");
  command->add_option("--ocio", options->color.ocio, "OCIO config file (or 'builtin'); default: $OCIO, else built-in");
  command->add_option("--write-config", options->writeConfig,
                      "Write the built-in OCIO config to FILE (for ocioconvert, or to start a studio config)");
  return {command, [options] { return runColors(*options); }};
}

}  // namespace fracaleido::cli
