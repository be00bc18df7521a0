#include "cli.h"

#include <iostream>
#include <vector>

#include "commands/command.h"
#include "core/errors.h"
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

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Fracaleido: keyframe animation of kaleidoscopic IFS fractals", "fracaleido"};
  app.set_version_flag("--version", std::string("fracaleido ") + kVersion);
  app.require_subcommand(1);

  // One file per command under app/commands/.
  const std::vector<Command> commands = {addStillCommand(app),   addValidateCommand(app), addDevicesCommand(app),
                                         addColorsCommand(app),  addEncodeCommand(app),   addRenderCommand(app),
                                         addEvalCommand(app),    addSweepCommand(app)};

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
    std::cerr << "fracaleido: error: " << e.what() << "\n";
    std::cerr << "Run 'fracaleido --help' for usage.\n";
    return kExitBadInput;
  }
  for (const Command& command : commands)
    if (command.app->parsed()) return runGuarded(command.action);
  return kExitBadInput;
}

}  // namespace fracaleido::cli
