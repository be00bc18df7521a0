#pragma once
// Shared by the colour tests: the fixture configs and the origins that errors point at.
#include <filesystem>
#include <string>

#include "color/config.h"

namespace fracaleido::color::testing {

inline std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(FRACALEIDO_TEST_DATA) / "color" / "fixtures" / name;
}

// The studio-style fixture: ACEScg working space, ACES2065-1 reference, ACES views first.
inline ColorConfig studioConfig() {
  return ColorConfig::load({fixture("studio_acescg.ocio"), SettingOrigin::fromFlag("--ocio")});
}

inline NamedSetting flag(const std::string& value, const std::string& name) {
  return {value, SettingOrigin::fromFlag(name)};
}

inline NamedSetting key(const std::string& value, const std::string& keyName, int line = 3, int column = 12) {
  return {value, SettingOrigin::fromKey(FileLoc{"shot.yaml", line, column}, keyName)};
}

}  // namespace fracaleido::color::testing
