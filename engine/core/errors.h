#pragma once
// Error kinds that cross module boundaries and decide the exit code:
//   InputError / UsageError -> 2 (bad input, found before anything is written)
//   Failure / InternalError -> 1 (something went wrong while working)
#include <stdexcept>
#include <string>

namespace fracaleido {

// A place in a user's file. line and column are 1-based; 0 means "unknown".
struct FileLoc {
  std::string file;
  int line = 0;
  int column = 0;
  // Set instead of a position when the value came from a command-line flag rather than the
  // file (`--set fractal.scale=abc`): the flag as written, which messages then blame.
  std::string flag{};  // {}: FileLoc{file, line, column} may leave it out (-Wmissing-field-initializers)

  bool known() const { return line > 0; }
  bool fromFlag() const { return !flag.empty(); }
  // "PATH:LINE:COL", just "PATH" when the position is unknown, or the flag.
  std::string toString() const;
};

// A problem in a timeline or sweep file. what() is "PATH:LINE:COL: error: KEY: message", or
// "fracaleido: error: FLAG: KEY: message" for a value a flag put there (FileLoc::flag).
class InputError : public std::runtime_error {
 public:
  InputError(FileLoc loc, std::string key, std::string message);
  const FileLoc& loc() const { return loc_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  FileLoc loc_;
  std::string key_;
  std::string message_;
};

// A bad command-line flag. what() is "fracaleido: error: FLAG: message".
class UsageError : public std::runtime_error {
 public:
  UsageError(std::string flag, std::string message);
  const std::string& flag() const { return flag_; }
  const std::string& message() const { return message_; }

 private:
  std::string flag_;
  std::string message_;
};

// A failure while working: device, driver, disk. Finished output is kept.
class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A defect in Fracaleido itself (for example a generated shader that does not compile).
// Reported as a bug, with enough context to find it.
class InternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fracaleido
