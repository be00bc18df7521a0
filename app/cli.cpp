#include "cli.h"

#include <iostream>
#include <vector>

#include "commands/command.h"
#include "core/errors.h"
#include "core/suggest.h"
#include "core/version.h"

namespace fracaleido::cli {
namespace {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// Engine errors become messages and exit codes here, in one place.
int runGuarded(const Action& action) {
  try {
    return action();
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const InternalError& e) {
    std::cerr << "fracaleido: " << e.what() << '\n';
    return kExitFailure;
  } catch (const Failure& e) {
    std::cerr << "fracaleido: error: " << e.what() << '\n';
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "fracaleido: internal error (please report this as a bug): " << e.what() << '\n';
    return kExitFailure;
  }
}

// CLI11 reports a mistyped flag as "The following arguments were not expected: 64x36
// --resolutoin", naming neither the flag first nor the one meant. Returns our message for the
// first unknown --flag, with the chosen command's nearest flag, or "" to keep CLI11's.
std::string unknownFlagMessage(const CLI::App& app, const std::vector<Command>& commands) {
  const CLI::App* chosen = &app;
  for (const Command& command : commands)
    if (command.app->parsed()) chosen = command.app;
  for (const std::string& extra : app.remaining(true)) {
    if (!extra.starts_with("--")) continue;
    const std::string flag = extra.substr(0, extra.find('='));
    std::vector<std::string> names;
    for (const CLI::Option* option : chosen->get_options())
      for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    const std::vector<std::string_view> candidates(names.begin(), names.end());
    return "fracaleido: error: " + flag + ": unknown option" + didYouMean(flag, candidates);
  }
  return "";
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Fracaleido: keyframe animation of kaleidoscopic IFS fractals", "fracaleido"};
  app.set_version_flag("--version", std::string("fracaleido ") + kVersion);
  app.require_subcommand(1);

  // One file per command under app/commands/.
  std::vector<Command> commands = {addStillCommand(app),  addValidateCommand(app), addDevicesCommand(app),
                                   addColorsCommand(app), addEncodeCommand(app),   addRenderCommand(app),
                                   addEvalCommand(app),   addSweepCommand(app),    addPreviewCommand(app),
                                   addAudioCommand(app),  addBakeAudioCommand(app)};
  for (Command& command : addExportCommands(app)) commands.push_back(std::move(command));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own usage errors are bad input too: exit 2, in our message format.
    const std::string unknownFlag = dynamic_cast<const CLI::ExtrasError*>(&e) ? unknownFlagMessage(app, commands) : "";
    std::cerr << (unknownFlag.empty() ? "fracaleido: error: " + std::string(e.what()) : unknownFlag) << "\n";
    std::cerr << "Run 'fracaleido --help' for usage.\n";
    return kExitBadInput;
  }
  for (const Command& command : commands)
    if (command.app->parsed()) return runGuarded(command.action);
  return kExitBadInput;
}

}  // namespace fracaleido::cli
