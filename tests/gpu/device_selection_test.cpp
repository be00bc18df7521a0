// Device choice over made-up device lists: no driver needed for these.
#include "gpu/device_selection.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace fracaleido::gpu {
namespace {

const std::vector<DeviceInfo> kMachine = {
    {0, "llvmpipe (LLVM 15.0.6, 256 bits)", "cpu", "1.3.230", "llvmpipe Mesa 22.3.6"},
    {1, "Intel(R) UHD Graphics 620", "integrated", "1.3.230", "Intel open-source Mesa driver"},
    {2, "NVIDIA GeForce RTX 3080", "discrete", "1.3.242", "NVIDIA 535.54"},
    {3, "Virtio GPU", "virtual", "1.2.0", "venus"},
};

std::string usageMessage(std::span<const DeviceInfo> devices, std::string_view request) {
  try {
    selectDevice(devices, request);
  } catch (const UsageError& e) {
    EXPECT_EQ(e.flag(), "--device");
    return e.what();
  }
  ADD_FAILURE() << "no UsageError for '" << request << "'";
  return {};
}

}  // namespace

TEST(DeviceSelection, AutomaticPrefersDiscreteThenIntegratedThenVirtualThenCpu) {
  EXPECT_EQ(selectDevice(kMachine, ""), 2u);
  const std::vector<DeviceInfo> noDiscrete = {kMachine[0], kMachine[3], kMachine[1]};
  EXPECT_EQ(selectDevice(noDiscrete, ""), 2u);  // the integrated one
  const std::vector<DeviceInfo> cpuAndVirtual = {kMachine[0], kMachine[3]};
  EXPECT_EQ(selectDevice(cpuAndVirtual, ""), 1u);
  EXPECT_EQ(selectDevice(std::span(kMachine).first(1), ""), 0u);
  const std::vector<DeviceInfo> other = {{0, "Odd", "other", "1.2.0", ""}, kMachine[0]};
  EXPECT_EQ(selectDevice(other, ""), 1u);
}

TEST(DeviceSelection, ByIndex) {
  EXPECT_EQ(selectDevice(kMachine, "0"), 0u);
  EXPECT_EQ(selectDevice(kMachine, "3"), 3u);
  EXPECT_EQ(selectDevice(kMachine, "003"), 3u);
}

TEST(DeviceSelection, ByCaseInsensitiveNameSubstring) {
  EXPECT_EQ(selectDevice(kMachine, "LLVMpipe"), 0u);
  EXPECT_EQ(selectDevice(kMachine, "rtx"), 2u);
  EXPECT_EQ(selectDevice(kMachine, "uhd graphics"), 1u);
  EXPECT_EQ(selectDevice(kMachine, "i"), 0u);  // several match: the first in enumeration order
}

TEST(DeviceSelection, NothingMatchesIsAUsageErrorListingTheDevices) {
  EXPECT_EQ(usageMessage(std::span(kMachine).first(1), "foo"),
            "fracaleido: error: --device: no Vulkan device matches 'foo' "
            "(available: 0: llvmpipe (LLVM 15.0.6, 256 bits))");
  EXPECT_EQ(usageMessage(std::span(kMachine).first(2), "7"),
            "fracaleido: error: --device: no Vulkan device matches '7' "
            "(available: 0: llvmpipe (LLVM 15.0.6, 256 bits), 1: Intel(R) UHD Graphics 620)");
  EXPECT_NE(usageMessage(kMachine, "99999999999999999999999").find("matches '99999999999999999999999'"),
            std::string::npos);
}

TEST(DeviceSelection, NoDevicesIsAFailure) {
  EXPECT_THROW(selectDevice({}, ""), Failure);
  EXPECT_THROW(selectDevice({}, "0"), Failure);
}

TEST(DeviceSelection, TypeRanks) {
  EXPECT_LT(deviceTypeRank("discrete"), deviceTypeRank("integrated"));
  EXPECT_LT(deviceTypeRank("integrated"), deviceTypeRank("virtual"));
  EXPECT_LT(deviceTypeRank("virtual"), deviceTypeRank("cpu"));
  EXPECT_LT(deviceTypeRank("cpu"), deviceTypeRank("other"));
}

}  // namespace fracaleido::gpu
