#include "render/tiles.h"

#include <gtest/gtest.h>

#include "render/passes.h"
#include "shaders/shared/frame_abi.h"

#include "core/errors.h"

namespace fracaleido::render {

TEST(Tiles, CoverTheImageExactlyOnce) {
  for (const glm::ivec2 resolution :
       {glm::ivec2(100, 60), glm::ivec2(256, 256), glm::ivec2(1, 1), glm::ivec2(513, 7)}) {
    for (const int tileSize : {1, 7, 24, 256}) {
      std::vector<int> covered(static_cast<size_t>(resolution.x * resolution.y), 0);
      for (const glm::ivec4& t : splitIntoTiles(resolution, tileSize)) {
        ASSERT_GE(t.z, 1);
        ASSERT_GE(t.w, 1);
        ASSERT_LE(t.z, tileSize);
        ASSERT_LE(t.w, tileSize);
        for (int y = t.y; y < t.y + t.w; ++y)
          for (int x = t.x; x < t.x + t.z; ++x) {
            ASSERT_LT(x, resolution.x);
            ASSERT_LT(y, resolution.y);
            ++covered[static_cast<size_t>(y * resolution.x + x)];
          }
      }
      for (int c : covered) ASSERT_EQ(c, 1) << resolution.x << "x" << resolution.y << " tile " << tileSize;
    }
  }
}

TEST(Tiles, EdgeTilesAreSmaller) {
  const auto tiles = splitIntoTiles({100, 60}, 24);
  ASSERT_EQ(tiles.size(), 5u * 3u);
  EXPECT_EQ(tiles.front(), glm::ivec4(0, 0, 24, 24));
  EXPECT_EQ(tiles[4], glm::ivec4(96, 0, 4, 24));
  EXPECT_EQ(tiles.back(), glm::ivec4(96, 48, 4, 12));
  EXPECT_THROW(splitIntoTiles({10, 10}, 0), InternalError);
}

// march.comp's invocations take 8 pixels (and march in parts) on a CPU device with enough to
// march to repay the larger shaders' compilation, else 2, and always 2 on a GPU.
TEST(MarchDispatch, RaysPerInvocationFollowTheDeviceAndTheWork) {
  const gpu::DeviceInfo cpu{0, "llvmpipe (LLVM 15.0.6, 256 bits)", "cpu", "1.3.230", "llvmpipe"};
  EXPECT_EQ(marchRaysFor(cpu, 1280u * 720u), 2);   // a 1280x720 still
  EXPECT_EQ(marchRaysFor(cpu, 1920u * 1080u), 2);  // just under 2 Mi pixels
  EXPECT_EQ(marchRaysFor(cpu, kEightRayPixels), 8);
  EXPECT_EQ(marchRaysFor(cpu, 3u * 1280u * 720u), 8);  // three frames of it
  EXPECT_EQ(marchRaysFor(cpu, 3840u * 2160u), 8);
  for (const char* type : {"discrete", "integrated", "virtual", "other"})
    EXPECT_EQ(marchRaysFor({0, "gpu", type, "1.3.0", "driver"}, 3840u * 2160u * 100u), 2) << type;
}

// The march's tiles: 1024 pixels a side on a CPU device (the most a march in parts takes), 512 on a GPU.
TEST(MarchDispatch, TileSizeFollowsTheDevice) {
  EXPECT_EQ(tileSizeFor({0, "llvmpipe (LLVM 15.0.6, 256 bits)", "cpu", "1.3.230", "llvmpipe"}), 1024);
  EXPECT_EQ(tileSizeFor({0, "llvmpipe (LLVM 15.0.6, 256 bits)", "cpu", "1.3.230", "llvmpipe"}),
            FRAC_CONTINUATION_PITCH);
  for (const char* type : {"discrete", "integrated", "virtual", "other"})
    EXPECT_EQ(tileSizeFor({0, "gpu", type, "1.3.0", "driver"}), 512) << type;
}

// The cone pass marches eight cones an invocation where the march takes eight rays (a CPU
// device with enough work planned), else two; the surface pass's normals go in eights there,
// in fours on a CPU device otherwise, in pairs on a GPU. The cone pass's workgroups (8x8
// invocations) cover the tile's blocks, two columns of four or two rows of one.
TEST(MarchDispatch, ConeAndSurfaceChainsFollowTheMarchAndTheDevice) {
  EXPECT_EQ(coneChainsFor(8), 8);
  EXPECT_EQ(coneChainsFor(4), 2);
  EXPECT_EQ(coneChainsFor(2), 2);
  const gpu::DeviceInfo cpu{0, "llvmpipe (LLVM 15.0.6, 256 bits)", "cpu", "1.3.230", "llvmpipe"};
  EXPECT_EQ(surfaceChainsFor(cpu, 8), 8);
  EXPECT_EQ(surfaceChainsFor(cpu, 2), 4);
  for (const char* type : {"discrete", "integrated", "virtual", "other"})
    EXPECT_EQ(surfaceChainsFor({0, "gpu", type, "1.3.0", "driver"}, 2), 2) << type;
  // 1280x720: 320x180 blocks, 160x45 invocations of eight (20x6 workgroups), 320x90 of two (40x12).
  EXPECT_EQ(coneGroupsFor({0, 0, 1280, 720}, 8).x, 20u);
  EXPECT_EQ(coneGroupsFor({0, 0, 1280, 720}, 8).y, 6u);
  EXPECT_EQ(coneGroupsFor({0, 0, 1280, 720}, 2).x, 40u);
  EXPECT_EQ(coneGroupsFor({0, 0, 1280, 720}, 2).y, 12u);
  // A 22-pixel tile at (22, 22) touches blocks 5..10 both ways: 6x6 blocks, 3x2 or 6x3 invocations.
  EXPECT_EQ(coneGroupsFor({22, 22, 22, 22}, 8).x, 1u);
  EXPECT_EQ(coneGroupsFor({22, 22, 22, 22}, 8).y, 1u);
}

// The block list has room for every block a tile touches wherever it lies (a tile's side
// spans at most tileSize / 4 + 2 blocks), never more than the frame's.
TEST(MarchDispatch, TheBlockListHoldsEveryBlockATileTouches) {
  const auto entries = [](glm::ivec2 resolution, int tileSize) {
    return blockListBytes(resolution, tileSize) / sizeof(uint32_t) - FRAC_BLOCK_LIST_HEADER;
  };
  EXPECT_EQ(entries({1280, 720}, 512), 130u * 130u);
  EXPECT_EQ(entries({100, 61}, 512), 25u * 16u);  // the frame's 25 x 16
  EXPECT_EQ(entries({100, 61}, 24), 8u * 8u);
  // Tiles of 7 pixels from x = 0, 7, 14, ...: the one at 7 spans pixels 7..13, blocks 1..3.
  EXPECT_EQ(entries({100, 61}, 7), 3u * 3u);
  for (int tileSize = 1; tileSize < 40; ++tileSize)
    for (int first = 0; first < 200; first += tileSize) {
      const int spanned = (first + tileSize - 1) / FRAC_CONE_BLOCK - first / FRAC_CONE_BLOCK + 1;
      EXPECT_LE(static_cast<uint64_t>(spanned * spanned), entries({4000, 4000}, tileSize)) << tileSize << " " << first;
    }
}

// The passes over the hit list take their workgroups in rows of at most the device's limit
// (65535 on lavapipe: 4.2 M hits, half a 4K frame, would pass it in one row).
TEST(MarchDispatch, PassesOverTheHitListTakeRowsOfWorkgroups) {
  const auto same = [](gpu::WorkGroups a, gpu::WorkGroups b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  EXPECT_TRUE(same(hitGroupsFor(0, 65535), {0, 1, 1}));
  EXPECT_TRUE(same(hitGroupsFor(64, 65535), {1, 1, 1}));
  EXPECT_TRUE(same(hitGroupsFor(65, 65535), {2, 1, 1}));
  EXPECT_TRUE(same(hitGroupsFor(3840u * 2160u, 65535), {65535, 2, 1}));  // 129600 workgroups
  EXPECT_TRUE(same(hitGroupsFor(1000, 3), {3, 6, 1}));                   // 16 workgroups
  EXPECT_TRUE(same(hitGroupsFor(1000, 0), {1, 16, 1}));
}

// One indirect dispatch of a tile (the march over its blocks, the surface pass over its hits)
// grows in x alone; the renderer refuses tiles that could pass Vulkan's least limit.
TEST(MarchDispatch, TheLargestTileStaysWithinOneRowOfWorkgroups) {
  EXPECT_EQ(largestTileGroups({1280, 720}, 512), 2113u);  // 130 x 130 blocks, 8 a workgroup
  EXPECT_EQ(largestTileGroups({100, 60}, 24), 8u);        // 8 x 8 blocks (24 x 24 hits: 5 workgroups)
  EXPECT_LE(largestTileGroups({8192, 8192}, 2888), kLeastMaxWorkGroups);
  EXPECT_GT(largestTileGroups({8192, 8192}, 2900), kLeastMaxWorkGroups);
}

}  // namespace fracaleido::render
