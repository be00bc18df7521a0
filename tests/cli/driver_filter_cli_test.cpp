// The executable's use of gpu/driver_filter.h: with no DRM render node, `devices` lists the
// same devices without the loader ever opening Mesa's hardware drivers; a user's own
// VK_LOADER_DRIVERS_SELECT wins.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gpu/driver_filter.h"
#include "run_command.h"

namespace fracaleido::testing {
namespace {

bool opened(const CommandResult& result, const std::string& library) {
  return result.err.find("file=/usr/lib/x86_64-linux-gnu/" + library + " [0];  dynamically loaded by") !=
         std::string::npos;
}

class DriverFilterCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (gpu::hasDrmRenderNode()) GTEST_SKIP() << "this machine has a DRM render node: every driver is opened";
    if (!std::filesystem::exists("/usr/lib/x86_64-linux-gnu/libvulkan_intel.so"))
      GTEST_SKIP() << "Mesa's Intel driver is not installed (mesa-vulkan-drivers)";
  }
};

TEST_F(DriverFilterCli, WithoutARenderNodeOnlyLavapipeIsOpened) {
  const CommandResult result = runFracaleido("devices", "LD_DEBUG=files");
  ASSERT_EQ(result.exitCode, 0) << result.err.substr(0, 2000);
  EXPECT_NE(result.out.find("llvmpipe"), std::string::npos) << result.out;
  EXPECT_TRUE(opened(result, "libvulkan_lvp.so"));
  EXPECT_FALSE(opened(result, "libvulkan_intel.so"));
  EXPECT_FALSE(opened(result, "libvulkan_radeon.so"));
}

TEST_F(DriverFilterCli, TheUsersOwnSelectionIsKept) {
  const CommandResult result = runFracaleido("devices", "LD_DEBUG=files VK_LOADER_DRIVERS_SELECT='*intel_icd*,*lvp*'");
  ASSERT_EQ(result.exitCode, 0) << result.err.substr(0, 2000);
  EXPECT_TRUE(opened(result, "libvulkan_lvp.so"));
  EXPECT_TRUE(opened(result, "libvulkan_intel.so"));
  EXPECT_FALSE(opened(result, "libvulkan_radeon.so"));
}

}  // namespace
}  // namespace fracaleido::testing
