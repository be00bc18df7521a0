// The anti-aliasing sample pattern: fixed, inside the pixel, stratified.
#include "render/sample_pattern.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "core/errors.h"

namespace fracaleido::render {

TEST(SamplePattern, OneSampleIsThePixelCentre) {
  EXPECT_EQ(samplePositions(1), std::vector<glm::vec2>{glm::vec2(0.5f, 0.5f)});
}

TEST(SamplePattern, EveryRowAndColumnStripHoldsOneSample) {
  for (int n : {2, 3, 4, 5, 8, 16, 64}) {
    const std::vector<glm::vec2> positions = samplePositions(n);
    ASSERT_EQ(positions.size(), size_t(n));
    std::set<int> columns, rows;
    for (const glm::vec2& p : positions) {
      ASSERT_GE(p.x, 0.0f);
      ASSERT_LT(p.x, 1.0f);
      ASSERT_GE(p.y, 0.0f);
      ASSERT_LT(p.y, 1.0f);
      columns.insert(int(std::floor(p.x * float(n))));
      rows.insert(int(std::floor(p.y * float(n))));
    }
    EXPECT_EQ(columns.size(), size_t(n)) << n << " samples";
    // Rows too where the radical inverse's strata line up: powers of two.
    if ((n & (n - 1)) == 0) {
      EXPECT_EQ(rows.size(), size_t(n)) << n << " samples";
    }
  }
}

TEST(SamplePattern, SixteenSamplesFillAFourByFourGrid) {
  std::set<int> cells;
  for (const glm::vec2& p : samplePositions(16)) cells.insert(int(p.y * 4) * 4 + int(p.x * 4));
  EXPECT_EQ(cells.size(), 16u);
}

TEST(SamplePattern, IsTheSameEveryTimeAndRejectsNoSamples) {
  EXPECT_EQ(samplePositions(7), samplePositions(7));
  EXPECT_THROW(samplePositions(0), InternalError);
}

}  // namespace fracaleido::render
