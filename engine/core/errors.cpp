#include "core/errors.h"

namespace fracaleido {

std::string FileLoc::toString() const {
  if (fromFlag()) return flag;
  if (!known()) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

// A value from a flag is the command line's fault: reported like a flag error, in the same format.
static std::string inputErrorText(const FileLoc& loc, const std::string& key, const std::string& message) {
  const std::string rest = (key.empty() ? "" : key + ": ") + message;
  if (loc.fromFlag()) return "fracaleido: error: " + loc.flag + ": " + rest;
  return loc.toString() + ": error: " + rest;
}

InputError::InputError(FileLoc loc, std::string key, std::string message)
    : std::runtime_error(inputErrorText(loc, key, message)),
      loc_(std::move(loc)),
      key_(std::move(key)),
      message_(std::move(message)) {}

UsageError::UsageError(std::string flag, std::string message)
    : std::runtime_error("fracaleido: error: " + (flag.empty() ? "" : flag + ": ") + message),
      flag_(std::move(flag)),
      message_(std::move(message)) {}

}  // namespace fracaleido
