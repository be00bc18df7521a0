#include "render/memory_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/aovs.h"
#include "core/errors.h"
#include "render/passes.h"
#include "shaders/shared/frame_abi.h"

namespace fracaleido::render {
namespace {

// Keep in step with FrameRenderer::Impl: surface and trap (rgba32f), normal, ao and aoBlurred
// (rgba16f), glow (rgba32f) and shadow and shadowMore (rgba16f) where the options want them
// (a 1x1 image each where not: not counted), then the shade pass's outputs (rgba32f): colour, and with AOVs the AOV
// images of core/aovs.h's table.
constexpr int kWorkImages = 2;
constexpr int kHalfImages = 3;
constexpr int kAovOutputs = static_cast<int>(kAovImages);
constexpr uint64_t kBytesPerTexel = gpu::texelBytes(gpu::ImagePrecision::Float32);
constexpr uint64_t kBytesPerHalfTexel = gpu::texelBytes(gpu::ImagePrecision::Float16);

std::string sizeText(glm::ivec2 resolution) {
  return std::to_string(resolution.x) + "x" + std::to_string(resolution.y);
}

}  // namespace

FrameMemory frameMemory(glm::ivec2 resolution, const RendererOptions& options, uint64_t maxStorageBufferBytes) {
  if (options.tileSize < 1)
    throw InternalError("frameMemory: tile size " + std::to_string(options.tileSize) +
                        " (resolve the automatic choice first: render::resolvedOptions)");
  FrameMemory memory;
  memory.resolution = resolution;
  const auto width = static_cast<uint64_t>(resolution.x), height = static_cast<uint64_t>(resolution.y);
  memory.planeBytes = width * height * kBytesPerTexel;
  memory.outputImages = 1 + (options.aovs ? kAovOutputs : 0);
  memory.images = kWorkImages + (options.glow ? 1 : 0) + memory.outputImages;
  memory.halfPlaneBytes = width * height * kBytesPerHalfTexel;
  memory.halfImages = kHalfImages + (options.shadows ? 1 : 0) + (options.shadowsBeyondFourLights ? 1 : 0);
  memory.standInBytes = (options.glow ? 0 : kBytesPerTexel) + (options.shadows ? 0 : kBytesPerHalfTexel) +
                        (options.shadowsBeyondFourLights ? 0 : kBytesPerHalfTexel);
  const glm::ivec2 blocks = coneBlocks(resolution);
  memory.coneBytes = static_cast<uint64_t>(blocks.x) * static_cast<uint64_t>(blocks.y) * kBytesPerTexel;
  if (marchesInParts(options.marchRays, options.marchInParts, options.tileSize)) {
    const glm::ivec2 continuation = continuationSize(resolution, options.tileSize);
    memory.continuationBytes =
        static_cast<uint64_t>(continuation.x) * static_cast<uint64_t>(continuation.y) * kBytesPerTexel;
  }
  const uint64_t bandRowBytes = width * kBytesPerTexel * static_cast<uint64_t>(memory.outputImages);
  const uint64_t rows = options.readbackRows > 0 ? static_cast<uint64_t>(options.readbackRows)
                                                 : std::max<uint64_t>(1, kStagingBudgetBytes / bandRowBytes);
  memory.bandRows = static_cast<int>(std::min(rows, height));
  memory.stagingBytes = bandRowBytes * static_cast<uint64_t>(memory.bandRows);
  const uint64_t hitListLimit = hitListLimitBytes(maxStorageBufferBytes, options.hitListBudgetBytes);
  memory.hitListCoversFrame = hitListCovers(resolution, hitListLimit);
  memory.hitListBytes = hitListBytes(hitListPixels(resolution, options.tileSize, hitListLimit));
  memory.blockListBytes = blockListBytes(resolution, options.tileSize);
  memory.fixedBytes = sizeof(abi::FrameUniforms);
  return memory;
}

std::optional<std::string> whyFrameDoesNotFit(const FrameMemory& memory, const gpu::DeviceLimits& limits,
                                              const std::string& deviceName) {
  const std::string size = sizeText(memory.resolution);
  const auto longestSide = static_cast<uint32_t>(std::max(memory.resolution.x, memory.resolution.y));
  if (longestSide > limits.maxImageDimension2D)
    return size + " is larger than the largest image " + deviceName + " makes (" +
           std::to_string(limits.maxImageDimension2D) + " pixels a side)";
  if (limits.maxMemoryAllocationBytes > 0 && memory.planeBytes > limits.maxMemoryAllocationBytes)
    return size + " needs " + describeBytes(memory.planeBytes) + " per image, more than the " +
           describeBytes(limits.maxMemoryAllocationBytes) + " " + deviceName + " allocates at once";
  const std::string needs = size + " needs " + describeBytes(memory.totalBytes()) + " of device memory (" +
                            std::to_string(memory.images) + " images of " + describeBytes(memory.planeBytes) + ", " +
                            std::to_string(memory.halfImages) + " of " + describeBytes(memory.halfPlaneBytes) +
                            " and a " + describeBytes(memory.stagingBytes) + " read-back buffer)";
  if (limits.sharedHeap) {
    if (limits.imageHeapBytes > 0 && memory.totalBytes() > limits.imageHeapBytes)
      return needs + ", " + deviceName + " has " + describeBytes(limits.imageHeapBytes);
    return std::nullopt;
  }
  if (limits.imageHeapBytes > 0 && memory.imageBytes() > limits.imageHeapBytes)
    return needs + ", " + deviceName + " has " + describeBytes(limits.imageHeapBytes) + " for images";
  if (limits.bufferHeapBytes > 0 && memory.bufferBytes() > limits.bufferHeapBytes)
    return needs + ", " + deviceName + " has " + describeBytes(limits.bufferHeapBytes) + " for host-visible buffers";
  return std::nullopt;
}

std::string describeBytes(uint64_t bytes) {
  constexpr const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB"};
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  double value = static_cast<double>(bytes) / 1024.0;
  size_t unit = 0;
  while (value >= 1024.0 && unit + 1 < std::size(kUnits)) {
    value /= 1024.0;
    ++unit;
  }
  // One decimal below 10 (1.5 GiB), whole numbers above (80 GiB); never "2.0".
  const double rounded = value < 10 ? std::round(value * 10) / 10 : std::round(value);
  char text[32];
  std::snprintf(text, sizeof text, "%g %s", rounded, kUnits[unit]);
  return text;
}

}  // namespace fracaleido::render
