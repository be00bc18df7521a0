#pragma once
// Which physical device a --device value names. Pure logic over DeviceInfo lists, so it is
// tested with made-up device lists (vk-bootstrap's habit) as well as with the real driver.
#include <span>
#include <string>
#include <string_view>

#include "gpu/context.h"

namespace fracaleido::gpu {

// Rank for automatic selection: discrete 0, integrated 1, virtual 2, cpu 3, other 4.
int deviceTypeRank(std::string_view type);

// The position in `devices` of the device `request` names:
//   ""           the best-ranked device (the first of equal rank),
//   all digits   the device with that DeviceInfo::index,
//   otherwise    the first device whose name contains `request`, ignoring case.
// UsageError("--device", "no Vulkan device matches 'foo' (available: 0: NAME, 1: NAME)") when
// nothing matches; Failure when `devices` is empty.
size_t selectDevice(std::span<const DeviceInfo> devices, std::string_view request);

// "0: llvmpipe (LLVM 15.0.6, 256 bits), 1: ..." for messages.
std::string describeDevices(std::span<const DeviceInfo> devices);

}  // namespace fracaleido::gpu
