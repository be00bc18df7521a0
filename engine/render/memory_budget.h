#pragma once
// What one frame costs the device, worked out before anything is allocated, and whether the
// device can hold it, so a frame that cannot fit is refused with a sentence a user can act on
// instead of a VkResult halfway through the allocations (job/frame_fit.h makes the call).
// frameMemory() counts what FrameRenderer's constructor allocates: keep the two in step.
#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "gpu/context.h"

namespace fracaleido::render {

struct FrameMemory {
  glm::ivec2 resolution{0, 0};
  uint64_t planeBytes = 0;   // one rgba32f plane of the frame: width * height * 16
  int images = 0;            // G-buffer, AO, blur scratch and the shade pass's outputs
  int readbackBuffers = 0;   // host-visible copies of the outputs
  uint64_t fixedBytes = 0;   // the uniform block
  uint64_t imageBytes() const { return planeBytes * static_cast<uint64_t>(images); }
  uint64_t bufferBytes() const { return planeBytes * static_cast<uint64_t>(readbackBuffers) + fixedBytes; }
  uint64_t totalBytes() const { return imageBytes() + bufferBytes(); }
};

// The device memory a FrameRenderer of this resolution allocates (sides >= 1).
FrameMemory frameMemory(glm::ivec2 resolution);

// Why the device cannot hold the frame, as a sentence that starts with the resolution
// ("16384x16384 needs 4 GiB per image, more than the 2 GiB ... allocates at once"), or nothing
// when it fits: each side within maxImageDimension2D, each plane within one allocation, and
// the images and buffers within the heaps they are allocated from.
std::optional<std::string> whyFrameDoesNotFit(const FrameMemory& memory, const gpu::DeviceLimits& limits,
                                              const std::string& deviceName);

// "80 GiB", "1.5 GiB", "512 MiB", "12 KiB", "100 bytes": memory sizes in messages.
std::string describeBytes(uint64_t bytes);

}  // namespace fracaleido::render
