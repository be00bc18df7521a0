#include "gpu/driver_filter.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace fracaleido::gpu {
namespace {

// Manifests of the drivers that need a DRM render node: Mesa's Intel (anv, hasvk), AMD (radv),
// NVIDIA (nvk), Qualcomm, Broadcom, Arm Mali, PowerVR, Apple and virtio-gpu drivers, and
// AMDVLK (amd_icd64.json). Never lavapipe, nor NVIDIA's own driver (nvidia_icd.json), which
// finds its GPUs through /dev/nvidia*.
constexpr const char* kRenderNodeDrivers =
    "*intel_icd*,*intel_hasvk_icd*,*radeon_icd*,*nouveau_icd*,*freedreno_icd*,*broadcom_icd*,"
    "*panfrost_icd*,*powervr_mesa_icd*,*asahi_icd*,*virtio_icd*,amd_icd*";

constexpr const char* kUserChoices[] = {"VK_ICD_FILENAMES", "VK_DRIVER_FILES", "VK_ADD_DRIVER_FILES",
                                        "VK_LOADER_DRIVERS_SELECT", "VK_LOADER_DRIVERS_DISABLE"};

}  // namespace

std::optional<std::string> driversToSkip(const std::function<const char*(const char*)>& environment,
                                         bool hasRenderNode) {
  if (hasRenderNode) return std::nullopt;
  for (const char* name : kUserChoices)
    if (const char* value = environment(name); value != nullptr && *value != '\0') return std::nullopt;
  return std::string(kRenderNodeDrivers);
}

bool hasDrmRenderNode() {
  std::error_code error;
  for (std::filesystem::directory_iterator it("/dev/dri", error), end; !error && it != end; it.increment(error))
    if (it->path().filename().string().starts_with("renderD")) return true;
  return false;
}

void skipDriversWithoutDevices() {
  const std::optional<std::string> skip =
      driversToSkip([](const char* name) { return std::getenv(name); }, hasDrmRenderNode());
  if (skip) ::setenv("VK_LOADER_DRIVERS_DISABLE", skip->c_str(), 0);
}

}  // namespace fracaleido::gpu
