#include "color/setting.h"

namespace fracaleido::color {

void SettingOrigin::fail(const std::string& message) const {
  if (!flag.empty()) throw UsageError(flag, message);
  throw InputError(loc, key, message);
}

}  // namespace fracaleido::color
