// gpu/driver_filter.h: which Vulkan drivers the loader is told to skip, over made-up
// environments (no driver needed).
#include "gpu/driver_filter.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace fracaleido::gpu {
namespace {

std::function<const char*(const char*)> environment(const std::map<std::string, std::string>& values) {
  return [values](const char* name) -> const char* {
    const auto found = values.find(name);
    return found == values.end() ? nullptr : found->second.c_str();
  };
}

TEST(DriverFilter, WithoutARenderNodeTheDrmDriversAreSkippedAndLavapipeAndNvidiaAreNot) {
  const std::optional<std::string> skip = driversToSkip(environment({}), false);
  ASSERT_TRUE(skip.has_value());
  for (const char* glob : {"*intel_icd*", "*intel_hasvk_icd*", "*radeon_icd*", "*nouveau_icd*", "amd_icd*"})
    EXPECT_NE(skip->find(glob), std::string::npos) << glob;
  EXPECT_EQ(skip->find("lvp"), std::string::npos);
  EXPECT_EQ(skip->find("nvidia"), std::string::npos);
  EXPECT_EQ(skip->find(' '), std::string::npos) << "the loader splits on commas only";
}

TEST(DriverFilter, ARenderNodeKeepsEveryDriver) { EXPECT_EQ(driversToSkip(environment({}), true), std::nullopt); }

TEST(DriverFilter, TheUsersOwnChoiceOfDriversIsLeftAlone) {
  for (const char* name : {"VK_ICD_FILENAMES", "VK_DRIVER_FILES", "VK_ADD_DRIVER_FILES", "VK_LOADER_DRIVERS_SELECT",
                           "VK_LOADER_DRIVERS_DISABLE"}) {
    EXPECT_EQ(driversToSkip(environment({{name, "/x/intel_icd.x86_64.json"}}), false), std::nullopt) << name;
    EXPECT_TRUE(driversToSkip(environment({{name, ""}}), false).has_value()) << name << " set but empty";
  }
  EXPECT_TRUE(driversToSkip(environment({{"VK_INSTANCE_LAYERS", "x"}}), false).has_value());
}

}  // namespace
}  // namespace fracaleido::gpu
