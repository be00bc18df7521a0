#include "gpu/device_selection.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

#include "core/errors.h"

namespace fracaleido::gpu {
namespace {

std::string lowercase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool allDigits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

}  // namespace

int deviceTypeRank(std::string_view type) {
  constexpr std::array<std::string_view, 4> kPreference = {"discrete", "integrated", "virtual", "cpu"};
  for (size_t i = 0; i < kPreference.size(); ++i)
    if (kPreference[i] == type) return static_cast<int>(i);
  return static_cast<int>(kPreference.size());
}

std::string describeDevices(std::span<const DeviceInfo> devices) {
  std::string out;
  for (const DeviceInfo& d : devices) {
    if (!out.empty()) out += ", ";
    out += std::to_string(d.index) + ": " + d.name;
  }
  return out;
}

size_t selectDevice(std::span<const DeviceInfo> devices, std::string_view request) {
  if (devices.empty())
    throw Failure("no Vulkan device found (is a Vulkan driver installed? Mesa's lavapipe runs on any CPU)");

  if (request.empty()) {
    const auto best = std::min_element(devices.begin(), devices.end(), [](const DeviceInfo& a, const DeviceInfo& b) {
      return deviceTypeRank(a.type) < deviceTypeRank(b.type);
    });
    return static_cast<size_t>(best - devices.begin());
  }

  const auto matches = [&](const DeviceInfo& d) {
    if (allDigits(request)) {
      long index = -1;  // stays -1 (matches nothing) when the number overflows
      std::from_chars(request.data(), request.data() + request.size(), index);
      return index == d.index;
    }
    return lowercase(d.name).find(lowercase(request)) != std::string::npos;
  };
  const auto found = std::find_if(devices.begin(), devices.end(), matches);
  if (found == devices.end())
    throw UsageError("--device", "no Vulkan device matches '" + std::string(request) +
                                     "' (available: " + describeDevices(devices) + ")");
  return static_cast<size_t>(found - devices.begin());
}

}  // namespace fracaleido::gpu
