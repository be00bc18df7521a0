// The sample patterns: where each anti-aliasing sample looks in its pixel, through the lens and
// in the shutter interval: fixed, stratified, and unrelated to each other.
#include "render/sample_pattern.h"

#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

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

namespace {

// The correlation coefficient of two sequences.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const auto n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) * (a[i] - ma);
    bb += (b[i] - mb) * (b[i] - mb);
  }
  return ab / std::sqrt(aa * bb);
}

}  // namespace

TEST(LensPattern, OneSampleIsTheLensCentreAndEveryPointIsOnTheDisk) {
  EXPECT_EQ(lensPositions(1), std::vector<glm::vec2>{glm::vec2(0.0f, 0.0f)});
  for (int n : {2, 4, 7, 16, 64})
    for (const glm::vec2& p : lensPositions(n)) EXPECT_LE(glm::length(p), 1.0f + 1e-6f) << n << " samples";
  EXPECT_EQ(lensPositions(9), lensPositions(9));
}

// Spread like the disk itself: centred, E[|p|^2] = 1/2 and E[x^2] = E[y^2] = 1/4 (what the
// circle of confusion's width is measured by, tests/job/camera_blur_test.cpp), as many points in
// every ring of equal area and in every quarter of the disk to within one.
TEST(LensPattern, CoversTheDiskEvenly) {
  for (int n : {8, 16, 32, 64}) {
    const std::vector<glm::vec2> points = lensPositions(n);
    glm::dvec2 mean(0);
    double rr = 0, xx = 0;
    std::map<int, int> rings, quarters;
    for (const glm::vec2& p : points) {
      mean += glm::dvec2(p) / double(n);
      rr += glm::dot(glm::dvec2(p), glm::dvec2(p)) / n;
      xx += double(p.x) * p.x / n;
      ++rings[int(glm::dot(p, p) * 4)];
      ++quarters[(p.x < 0 ? 1 : 0) + (p.y < 0 ? 2 : 0)];
    }
    EXPECT_NEAR(mean.x, 0, 0.05) << n;
    EXPECT_NEAR(mean.y, 0, 0.05) << n;
    EXPECT_NEAR(rr, 0.5, 1e-6) << n;
    EXPECT_NEAR(xx, 0.25, n < 16 ? 0.06 : 0.03) << n;  // as round as 8 points can be
    for (int ring = 0; ring < 4; ++ring) EXPECT_EQ(rings[ring], n / 4) << n << " samples, ring " << ring;
    for (int quarter = 0; quarter < 4; ++quarter) EXPECT_NEAR(quarters[quarter], n / 4, 1) << n << " samples";
  }
}

TEST(ShutterPattern, EachSampleHasAStratumOfTheIntervalOfItsOwn) {
  EXPECT_EQ(shutterPositions(1), std::vector<float>{0.5f});
  for (int n : {2, 5, 16, 64}) {
    std::set<int> strata;
    for (const float u : shutterPositions(n)) {
      EXPECT_FLOAT_EQ(u * float(n) - std::floor(u * float(n)), 0.5f) << n;  // a stratum's centre
      strata.insert(int(u * float(n)));
    }
    EXPECT_EQ(strata.size(), size_t(n)) << n;
  }
}

// Where a sample lies in its pixel, on the lens and in the shutter interval are unrelated: were
// they related, a moving or defocused edge would blur along one diagonal of a pixel only. (Four
// points cannot be unrelated in five dimensions: from eight.)
TEST(SamplePattern, PixelLensAndTimeAreUncorrelated) {
  for (int n : {8, 16, 64}) {
    std::vector<double> px, py, lx, ly, t;
    for (const glm::vec2& p : samplePositions(n)) px.push_back(p.x), py.push_back(p.y);
    for (const glm::vec2& p : lensPositions(n)) lx.push_back(p.x), ly.push_back(p.y);
    for (const float u : shutterPositions(n)) t.push_back(u);
    // Across the patterns (within one, x and y are the Hammersley set's, related as it has them).
    for (const auto* a : {&px, &py})
      for (const auto* b : {&lx, &ly, &t}) EXPECT_LT(std::abs(correlation(*a, *b)), n < 16 ? 0.25 : 0.15) << n;
    for (const auto* a : {&lx, &ly}) EXPECT_LT(std::abs(correlation(*a, t)), n < 16 ? 0.25 : 0.15) << n;
  }
}

}  // namespace fracaleido::render
