// The memory a frame needs, and the refusals, against made-up device limits (no device).
#include <gtest/gtest.h>

#include "core/errors.h"
#include "render/memory_budget.h"

namespace fracaleido::render {
namespace {

constexpr uint64_t kGiB = uint64_t{1} << 30;
// The figures below are of a GPU's 512-pixel tiles (render::tileSizeFor; a CPU device's are 1024).
constexpr RendererOptions kTiles512{.tileSize = 512};

// lavapipe as Mesa 22 reports it, with the host's memory as its heap (here: 16 GiB).
gpu::DeviceLimits lavapipeLike() {
  gpu::DeviceLimits limits;
  limits.maxImageDimension2D = 16384;
  limits.maxMemoryAllocationBytes = 2 * kGiB;
  limits.imageHeapBytes = limits.bufferHeapBytes = 16 * kGiB;
  limits.sharedHeap = true;
  return limits;
}

TEST(MemoryBudget, CountsEveryImageAndTheStagingBufferOfTheRenderer) {
  const FrameMemory m = frameMemory({1920, 1080}, kTiles512);
  EXPECT_EQ(m.planeBytes, 1920u * 1080u * 16u);     // rgba32f
  EXPECT_EQ(m.images, 9);                           // surface, trap, glow and the 6 outputs
  EXPECT_EQ(m.halfPlaneBytes, 1920u * 1080u * 8u);  // rgba16f
  EXPECT_EQ(m.halfImages, 5);                       // normal, AO, the blur's scratch and two of shadows
  EXPECT_EQ(m.outputImages, 6);
  EXPECT_EQ(m.coneBytes, 480u * 270u * 16u);  // a texel per 4x4 block
  EXPECT_EQ(m.imageBytes(), 9u * 33177600u + 5u * 16588800u + m.coneBytes);
  // A band of 182 rows of 6 outputs (184320 bytes a row) is the most that fits 32 MiB.
  EXPECT_EQ(m.bandRows, 182);
  EXPECT_EQ(m.stagingBytes, 182u * 184320u);
  EXPECT_LE(m.stagingBytes, kStagingBudgetBytes);
  EXPECT_GT(m.stagingBytes + 184320u, kStagingBudgetBytes);
  // The hit list of the whole frame: its 8 header words and a word a pixel.
  EXPECT_EQ(m.hitListBytes, (8u + 1920u * 1080u) * 4u);
  // The block list of a 512-pixel tile: its header (4 words, then 4 for each rest part of the
  // march: 24) and a word for each of 130 x 130 blocks.
  EXPECT_EQ(m.blockListBytes, (24u + 130u * 130u) * 4u);
  // No continuation image unless the march has eight rays an invocation (and comes in parts);
  // two halves, each a texel a pixel of a tile.
  EXPECT_EQ(m.continuationBytes, 0u);
  EXPECT_EQ(frameMemory({1920, 1080}, {.tileSize = 512, .marchRays = 8}).continuationBytes, 2u * 512u * 512u * 16u);
  EXPECT_EQ(frameMemory({1920, 1080}, {.tileSize = 512, .marchRays = 8}).imageBytes(),
            m.imageBytes() + 2u * 512u * 512u * 16u);
  // No more than the frame's pixels, in rows of 1024 texels: 60000 in 59 rows.
  EXPECT_EQ(frameMemory({300, 200}, {.tileSize = 512, .marchRays = 8}).continuationBytes, 1024u * 2u * 59u * 16u);
  EXPECT_EQ(frameMemory({1920, 1080}, {.tileSize = 512, .marchRays = 8, .marchInParts = false}).continuationBytes, 0u);
  EXPECT_EQ(frameMemory({1920, 1080}, {.tileSize = 512, .marchRays = 2}).continuationBytes, 0u);
  EXPECT_EQ(frameMemory({1920, 1080}, {.tileSize = 512, .marchRays = 4}).continuationBytes, 0u);
  // Tiles larger than FRAC_CONTINUATION_PITCH march in one part.
  EXPECT_EQ(frameMemory({1920, 1080}, {.tileSize = 2048, .marchRays = 8}).continuationBytes, 0u);
  EXPECT_GT(frameMemory({1920, 1080}, {.tileSize = 1024, .marchRays = 8}).continuationBytes, 0u);
  EXPECT_EQ(m.totalBytes(), 9u * 33177600u + 5u * 16588800u + m.coneBytes + 182u * 184320u + m.hitListBytes +
                                m.blockListBytes + m.fixedBytes);
  EXPECT_GT(m.fixedBytes, 0u);  // the uniform block
  // Beyond kHitListBudgetBytes or one storage buffer, one 512x512 (or smaller) tile's.
  EXPECT_EQ(frameMemory({1920, 1080}, kTiles512, 8294432u).hitListBytes, 8294432u);
  EXPECT_EQ(frameMemory({1920, 1080}, kTiles512, 8294431u).hitListBytes, (8u + 512u * 512u) * 4u);
  EXPECT_EQ(frameMemory({7680, 4320}, kTiles512).hitListBytes, (8u + 512u * 512u) * 4u);
  EXPECT_EQ(frameMemory({7680, 4320}, {.tileSize = 100}).hitListBytes, (8u + 100u * 100u) * 4u);
  EXPECT_EQ(frameMemory({5120, 2880}, kTiles512).hitListBytes, (8u + 5120u * 2880u) * 4u);
  // 4K: each plane 126.6 MiB, 9 of them and 5 half planes 1.42 GiB; 8K four times the images, the same staging.
  const FrameMemory uhd = frameMemory({3840, 2160}, kTiles512);
  EXPECT_EQ(uhd.planeBytes, 132710400u);
  EXPECT_EQ(uhd.bandRows, 91);
  const FrameMemory eightK = frameMemory({7680, 4320}, kTiles512);
  EXPECT_EQ(eightK.imageBytes(), uint64_t{9} * 530841600u + uint64_t{5} * 265420800u + 1920u * 1080u * 16u);
  EXPECT_EQ(eightK.stagingBytes, uint64_t{45} * 7680u * 16u * 6u);
}

// The shadows' and the glow's images only where the frames need them (RendererOptions::shadows,
// shadowsBeyondFourLights, glow): else a texel each stands in.
TEST(MemoryBudget, TheShadowAndGlowImagesOnlyWhereWanted) {
  const FrameMemory all = frameMemory({1920, 1080}, kTiles512);
  const FrameMemory none =
      frameMemory({1920, 1080}, {.tileSize = 512, .shadows = false, .shadowsBeyondFourLights = false, .glow = false});
  EXPECT_EQ(none.images, 8);
  EXPECT_EQ(none.halfImages, 3);
  EXPECT_EQ(none.standInBytes, 16u + 8u + 8u);
  EXPECT_EQ(all.imageBytes() - none.imageBytes(), 33177600u + 2u * 16588800u - 32u);
  const FrameMemory shadows =
      frameMemory({1920, 1080}, {.tileSize = 512, .shadowsBeyondFourLights = false, .glow = false});
  EXPECT_EQ(shadows.halfImages, 4);
  EXPECT_EQ(shadows.images, 8);
}

// The automatic tile size (0) is the device's to choose (render::resolvedOptions): counting
// memory without that choice would count the wrong tiles.
TEST(MemoryBudget, RefusesATileSizeLeftToTheDevice) {
  EXPECT_THROW(frameMemory({1920, 1080}), InternalError);
  EXPECT_THROW(frameMemory({1920, 1080}, {.tileSize = -1}), InternalError);
  EXPECT_NO_THROW(frameMemory({1920, 1080}, kTiles512));
}

TEST(MemoryBudget, WithoutAovsOnlyTheColourOutputIsAllocatedAndCopied) {
  const FrameMemory m = frameMemory({3840, 2160}, {.tileSize = 512, .aovs = false});
  EXPECT_EQ(m.images, 4);  // surface, trap, glow and the colour; normal, AO, the blur's scratch, shadows: half
  EXPECT_EQ(m.outputImages, 1);
  EXPECT_EQ(m.imageBytes(), 4u * 132710400u + 5u * 66355200u + 960u * 540u * 16u);  // and the cone pass's image
  EXPECT_EQ(m.bandRows, 546);                                                       // 61440 bytes a row
  EXPECT_EQ(m.stagingBytes, 546u * 61440u);
  EXPECT_EQ(frameMemory({1280, 720}, {.tileSize = 512, .aovs = false}).bandRows, 720);  // all of it in 14 MiB
}

TEST(MemoryBudget, TheStagingBufferHoldsAtLeastOneRowAndAtMostTheFrame) {
  EXPECT_EQ(frameMemory({64, 36}, kTiles512).bandRows, 36);  // the whole frame in one band
  EXPECT_EQ(frameMemory({64, 36}, kTiles512).stagingBytes, 64u * 36u * 16u * 6u);
  EXPECT_EQ(frameMemory({500000, 4}, kTiles512).bandRows, 1);  // one row of 6 outputs is 48 MB: still one row
  EXPECT_EQ(frameMemory({500000, 4}, kTiles512).stagingBytes, 500000u * 16u * 6u);
  // A forced band size (as tests use) is what the staging buffer holds, up to the frame's height.
  EXPECT_EQ(frameMemory({100, 60}, {.tileSize = 512, .readbackRows = 7}).stagingBytes, 7u * 100u * 16u * 6u);
  EXPECT_EQ(frameMemory({100, 60}, {.tileSize = 512, .readbackRows = 7}).bandRows, 7);
  EXPECT_EQ(frameMemory({100, 60}, {.tileSize = 512, .readbackRows = 1000}).bandRows, 60);
}

TEST(MemoryBudget, SaneFramesFit) {
  for (const glm::ivec2 size : {glm::ivec2(64, 36), glm::ivec2(3840, 2160), glm::ivec2(7680, 4320)})
    EXPECT_EQ(whyFrameDoesNotFit(frameMemory(size, kTiles512), lavapipeLike(), "llvmpipe"), std::nullopt) << size.x;
}

TEST(MemoryBudget, ASideBeyondTheLargestImageIsRefused) {
  gpu::DeviceLimits limits = lavapipeLike();
  limits.maxImageDimension2D = 8192;
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({8193, 16}, kTiles512), limits, "gpu0"),
            "8193x16 is larger than the largest image gpu0 makes (8192 pixels a side)");
}

TEST(MemoryBudget, APlaneBeyondOneAllocationIsRefused) {
  // 16384x16384 rgba32f is 4 GiB per image; lavapipe allocates at most 2 GiB at once.
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({16384, 16384}, kTiles512), lavapipeLike(), "llvmpipe"),
            "16384x16384 needs 4 GiB per image, more than the 2 GiB llvmpipe allocates at once");
  // 16384x8192 is exactly 2 GiB per image: allowed by that rule, but 19 GiB in all.
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({16384, 8192}, kTiles512), lavapipeLike(), "llvmpipe"),
            "16384x8192 needs 23 GiB of device memory (9 images of 2 GiB, 5 of 1 GiB and a 32 MiB read-back buffer), "
            "llvmpipe "
            "has 16 GiB");
}

TEST(MemoryBudget, SeparateHeapsAreCheckedEachForItsOwnAllocations) {
  gpu::DeviceLimits limits = lavapipeLike();
  limits.sharedHeap = false;
  limits.imageHeapBytes = 8 * kGiB;    // VRAM
  limits.bufferHeapBytes = 64 * kGiB;  // system memory
  // 7680x4320: 8 images of 506 MiB and 3 of 253 MiB = 4.7 GiB of VRAM, fine; 16384x8192: 19 GiB, not.
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({7680, 4320}, kTiles512), limits, "gpu0"), std::nullopt);
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({16384, 8192}, kTiles512), limits, "gpu0"),
            "16384x8192 needs 23 GiB of device memory (9 images of 2 GiB, 5 of 1 GiB and a 32 MiB read-back buffer), "
            "gpu0 has "
            "8 GiB for images");
  limits.imageHeapBytes = 64 * kGiB;
  limits.bufferHeapBytes = 16 << 20;  // a 16 MiB window of host-visible memory: less than the staging buffer
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({16384, 8192}, kTiles512), limits, "gpu0"),
            "16384x8192 needs 23 GiB of device memory (9 images of 2 GiB, 5 of 1 GiB and a 32 MiB read-back buffer), "
            "gpu0 has "
            "16 MiB for host-visible buffers");
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({16384, 8192}, {.tileSize = 512, .readbackRows = 8}), limits, "gpu0"),
            std::nullopt);
}

TEST(MemoryBudget, ASharedHeapHoldsImagesAndBuffersTogether) {
  gpu::DeviceLimits limits = lavapipeLike();
  limits.imageHeapBytes = limits.bufferHeapBytes = 2 * kGiB;  // the heap lavapipe reports, taken literally
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({3840, 2160}, kTiles512), limits, "llvmpipe"), std::nullopt);  // 1.24 GiB
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({5760, 3240}, kTiles512), limits, "llvmpipe"),
            "5760x3240 needs 3.2 GiB of device memory (9 images of 285 MiB, 5 of 142 MiB and a 32 MiB read-back "
            "buffer), llvmpipe has 2 GiB");
}

TEST(MemoryBudget, UnknownLimitsAreNotChecked) {
  gpu::DeviceLimits limits;
  limits.maxImageDimension2D = 16384;  // zero heap and allocation sizes: the device did not say
  EXPECT_EQ(whyFrameDoesNotFit(frameMemory({16384, 16384}, kTiles512), limits, "gpu0"), std::nullopt);
}

TEST(MemoryBudget, DescribesSizesForPeople) {
  EXPECT_EQ(describeBytes(100), "100 bytes");
  EXPECT_EQ(describeBytes(12 * 1024), "12 KiB");
  EXPECT_EQ(describeBytes(512 * 1024 * 1024), "512 MiB");
  EXPECT_EQ(describeBytes(3 * kGiB / 2), "1.5 GiB");
  EXPECT_EQ(describeBytes(2 * kGiB), "2 GiB");
  EXPECT_EQ(describeBytes(80 * kGiB + 123456), "80 GiB");
  EXPECT_EQ(describeBytes(3 * 1024 * kGiB), "3 TiB");
}

}  // namespace
}  // namespace fracaleido::render
