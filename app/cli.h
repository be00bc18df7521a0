#pragma once
// The command line: parse into option structs, call the engine's jobs, map errors to exit codes
// (0 done, 2 bad input or usage, 1 failure while working).
namespace fracaleido::cli {

int run(int argc, char** argv);

}  // namespace fracaleido::cli
