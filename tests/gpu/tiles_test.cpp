#include "render/tiles.h"

#include <gtest/gtest.h>

#include "render/passes.h"

#include "core/errors.h"

namespace fracaleido::render {

TEST(Tiles, CoverTheImageExactlyOnce) {
  for (const glm::ivec2 resolution : {glm::ivec2(100, 60), glm::ivec2(256, 256), glm::ivec2(1, 1), glm::ivec2(513, 7)}) {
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

// march.comp's invocations take 4 pixels of a column on a CPU device with enough to march
// to repay the larger shader's compilation, else 2, and always 2 on a GPU; the dispatch
// covers the tile's rows in those groups (8x8 invocations a workgroup).
TEST(MarchDispatch, RaysPerInvocationFollowTheDeviceAndTheWorkAndTheGroupsCoverTheTile) {
  const gpu::DeviceInfo cpu{0, "llvmpipe (LLVM 15.0.6, 256 bits)", "cpu", "1.3.230", "llvmpipe"};
  EXPECT_EQ(marchRaysFor(cpu, 1280u * 720u), 2);        // a 1280x720 still
  EXPECT_EQ(marchRaysFor(cpu, 1920u * 1080u), 2);       // just under 2 Mi pixels
  EXPECT_EQ(marchRaysFor(cpu, kFourRayPixels), 4);
  EXPECT_EQ(marchRaysFor(cpu, 3u * 1280u * 720u), 4);   // three frames of it
  EXPECT_EQ(marchRaysFor(cpu, 3840u * 2160u), 4);
  for (const char* type : {"discrete", "integrated", "virtual", "other"})
    EXPECT_EQ(marchRaysFor({0, "gpu", type, "1.3.0", "driver"}, 3840u * 2160u * 100u), 2) << type;
  const gpu::WorkGroups fours = marchGroupsFor({0, 0, 100, 61}, 4), pairs = marchGroupsFor({0, 0, 100, 61}, 2);
  EXPECT_EQ(fours.x, 13u);  // 100 columns
  EXPECT_EQ(fours.y, 2u);   // 16 invocations of 4 rows (the last with one)
  EXPECT_EQ(pairs.y, 4u);   // 31 invocations of 2 rows
  EXPECT_EQ(marchGroupsFor({0, 0, 8, 64}, 4).y, 2u);
  EXPECT_EQ(marchGroupsFor({0, 0, 8, 65}, 4).y, 3u);
}

}  // namespace fracaleido::render
