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
#include "render/frame_renderer.h"

namespace fracaleido::render {

// The most the read-back staging buffer holds: one band of rows of every output image. Small
// next to the frame's images (1.18 GiB at 4K with AOVs), big enough that a 4K frame with AOVs
// is 24 copies (each its own submission) rather than 2160.
inline constexpr uint64_t kStagingBudgetBytes = uint64_t{32} << 20;

struct FrameMemory {
  glm::ivec2 resolution{0, 0};
  uint64_t planeBytes = 0;          // one rgba32f image of the frame: width * height * 16
  int images = 0;                   // rgba32f: the G-buffer (surface, trap; glow) and the shade pass's outputs
  uint64_t halfPlaneBytes = 0;      // one rgba16f image of the frame: width * height * 8
  int halfImages = 0;               // rgba16f: normal, AO and the blur's scratch; the shadows
  uint64_t standInBytes = 0;        // the 1x1 images bound for those the options leave out
  int outputImages = 0;             // of those, the ones copied back: colour, and kAovImages more with AOVs
  uint64_t coneBytes = 0;           // the cone pass's image: a texel per block of FRAC_CONE_BLOCK pixels a side
  uint64_t continuationBytes = 0;   // the two-part march's rays going on (render::continuationSize), or 0
  int bandRows = 0;                 // rows of the frame per read-back band
  uint64_t stagingBytes = 0;        // the host-visible staging buffer: bandRows rows of every output
  uint64_t hitListBytes = 0;        // the march's hits of a sample, or of a tile (render::hitListPixels)
  bool hitListCoversFrame = false;  // a sample's hits (render::hitListCovers), not a tile's
  uint64_t blockListBytes = 0;      // the cone pass's blocks of a tile for the march (render::blockListBytes)
  uint64_t fixedBytes = 0;          // the uniform block
  uint64_t imageBytes() const {
    return planeBytes * static_cast<uint64_t>(images) + halfPlaneBytes * static_cast<uint64_t>(halfImages) + coneBytes +
           continuationBytes + standInBytes;
  }
  uint64_t bufferBytes() const { return stagingBytes + hitListBytes + blockListBytes + fixedBytes; }
  uint64_t totalBytes() const { return imageBytes() + bufferBytes(); }
};

// The device memory a FrameRenderer of this resolution and these options allocates (sides >= 1,
// options.readbackRows >= 0): its images (kAovImages more with options.aovs), and a staging
// buffer of options.readbackRows rows, or of as many rows as fit kStagingBudgetBytes (at least
// one; at most the frame's height).
// The hit list holds a whole sample's hits where that fits one storage buffer of
// `maxStorageBufferBytes` (render::hitListCovers), else one tile's. The continuation image of
// a march in parts is counted where options.marchRays says 8 (render::marchesInParts). The
// tile size and the march's rays must be resolved first (render::resolvedOptions), as the
// renderer does: an automatic tile size (0, the default) is an InternalError here.
FrameMemory frameMemory(glm::ivec2 resolution, const RendererOptions& options = {},
                        uint64_t maxStorageBufferBytes = UINT64_MAX);

// Why the device cannot hold the frame, as a sentence that starts with the resolution
// ("16384x16384 needs 4 GiB per image, more than the 2 GiB ... allocates at once"), or nothing
// when it fits: each side within maxImageDimension2D, each plane within one allocation, and
// the images and buffers within the heaps they are allocated from.
std::optional<std::string> whyFrameDoesNotFit(const FrameMemory& memory, const gpu::DeviceLimits& limits,
                                              const std::string& deviceName);

// "80 GiB", "1.5 GiB", "512 MiB", "12 KiB", "100 bytes": memory sizes in messages.
std::string describeBytes(uint64_t bytes);

}  // namespace fracaleido::render
