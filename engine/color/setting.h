#pragma once
// A colour setting the user chose, and where they chose it, so that an error about it points
// there: a flag ("--display", exit 2 as a UsageError), a timeline key (an InputError at the
// key's file:line:col) or the environment ("$OCIO", reported like a flag).
#include <string>

#include "core/errors.h"

namespace fracaleido::color {

struct SettingOrigin {
  std::string flag;  // "--display" or "$OCIO"; empty for a timeline key
  FileLoc loc;       // where the timeline key is written
  std::string key;   // "color_management.display"

  static SettingOrigin fromFlag(std::string flag) { return {std::move(flag), {}, {}}; }
  static SettingOrigin fromKey(FileLoc loc, std::string key) { return {{}, std::move(loc), std::move(key)}; }

  // "--display" / "color_management.display" / "$OCIO", for messages that mention it.
  std::string name() const { return flag.empty() ? key : flag; }
  // Throws UsageError(flag, message) or InputError(loc, key, message).
  [[noreturn]] void fail(const std::string& message) const;
};

struct NamedSetting {
  std::string value;
  SettingOrigin origin;
};

}  // namespace fracaleido::color
