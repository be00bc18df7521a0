#include "color/config.h"

namespace fracaleido::color {
namespace {

constexpr const char* kBuiltinName = "builtin";

ConfigSource fromSetting(const NamedSetting& setting) {
  if (setting.value == kBuiltinName) return {std::nullopt, setting.origin};
  return {std::filesystem::path(setting.value), setting.origin};
}

}  // namespace

std::string ConfigSource::describe() const {
  if (!file) return origin.name().empty() ? "built-in" : "built-in (from " + origin.name() + ")";
  return file->string() + " (from " + origin.name() + ")";
}

ConfigSource chooseConfig(const std::optional<NamedSetting>& ocioFlag,
                          const std::optional<NamedSetting>& timelineConfig, const char* ocioEnvironment) {
  if (ocioFlag) return fromSetting(*ocioFlag);
  if (timelineConfig) return fromSetting(*timelineConfig);
  if (ocioEnvironment != nullptr && *ocioEnvironment != '\0')
    return fromSetting({ocioEnvironment, SettingOrigin::fromFlag("$OCIO")});
  return {};
}

}  // namespace fracaleido::color
