#pragma once
// Which Vulkan drivers the loader need not open at all.
//
// Mesa's hardware drivers (and AMD's AMDVLK) find their GPUs through DRM render nodes,
// /dev/dri/renderD*. On a machine without any (a CPU-only server, a container without
// /dev/dri) they cannot offer a device, yet the loader still maps and relocates each of them
// (10 MB libraries and their own dependencies) for every command that asks for devices. The
// Vulkan loader (1.3.234
// and later) takes a list of drivers to skip in VK_LOADER_DRIVERS_DISABLE, globs matched
// against the drivers' manifest file names.
#include <functional>
#include <optional>
#include <string>

namespace fracaleido::gpu {

// The value for VK_LOADER_DRIVERS_DISABLE, or nothing to set: nothing where a render node
// exists, or where the user already chooses drivers through the loader's own variables
// (VK_ICD_FILENAMES, VK_DRIVER_FILES, VK_ADD_DRIVER_FILES, VK_LOADER_DRIVERS_SELECT,
// VK_LOADER_DRIVERS_DISABLE). `environment` returns a variable's value, or nullptr if unset.
std::optional<std::string> driversToSkip(const std::function<const char*(const char*)>& environment,
                                         bool hasRenderNode);

// Whether /dev/dri holds a render node (renderD*).
bool hasDrmRenderNode();

// Sets VK_LOADER_DRIVERS_DISABLE from driversToSkip for this process. Call from main() before
// any thread starts: setenv is not safe beside other threads' getenv.
void skipDriversWithoutDevices();

}  // namespace fracaleido::gpu
