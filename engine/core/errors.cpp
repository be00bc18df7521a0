#include "core/errors.h"

namespace fracaleido {

std::string FileLoc::toString() const {
  if (!known()) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

InputError::InputError(FileLoc loc, std::string key, std::string message)
    : std::runtime_error(loc.toString() + ": error: " + (key.empty() ? "" : key + ": ") + message),
      loc_(std::move(loc)),
      key_(std::move(key)),
      message_(std::move(message)) {}

UsageError::UsageError(std::string flag, std::string message)
    : std::runtime_error("fracaleido: error: " + (flag.empty() ? "" : flag + ": ") + message),
      flag_(std::move(flag)) {}

}  // namespace fracaleido
