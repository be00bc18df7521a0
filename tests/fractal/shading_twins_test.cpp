// The CPU twins of the shading's GLSL functions (orbit traps, cosine palette, DE-based AO) on
// cases worked out by hand; tests/gpu/distance_probe_test.cpp holds the GPU to them.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/color_math.h"
#include "fractal/ambient_occlusion.h"
#include "fractal/distance_estimator.h"
#include "fractal/palette.h"

namespace fracaleido::fractal {
namespace {

// No operators, scale 2, offset 0: the orbit is z_i = 2^i p.
FractalParams doubling(int iterations) {
  FractalParams params;
  params.iterations = iterations;
  params.scale = 2;
  params.offset = {0, 0, 0};
  return params;
}

// One plane fold x -> |x|, scale 1, offset (-1, 0, 0): DE = |(|x| - 1, y, z)| / 2, half the
// distance to the nearer of the points (1, 0, 0) and (-1, 0, 0). Its slope is 1/2 everywhere.
FractalParams twoPoints() {
  FractalParams params;
  params.iterations = 1;
  params.scale = 1;
  params.offset = {-1, 0, 0};
  params.operators = {makeOperator("plane_fold", {glm::vec3(1, 0, 0)})};
  return params;
}

}  // namespace

TEST(OrbitTraps, MinimaOverTheOrbitByHand) {
  // p = (0.5, 0, 0): iterates (1, 0, 0), (2, 0, 0), (4, 0, 0).
  TrapShapes shapes;
  shapes.point = {3, 0, 0};
  shapes.planeNormal = {1, 0, 0};
  shapes.planeDistance = 2.5f;
  const TrapDistances t = DistanceEstimator(doubling(3)).trapDistances({0.5f, 0, 0}, shapes);
  EXPECT_FLOAT_EQ(t.origin, 1.0f);  // |z_1|: the starting point itself does not count
  EXPECT_FLOAT_EQ(t.plane, 0.5f);   // |2 - 2.5|
  EXPECT_FLOAT_EQ(t.point, 1.0f);   // |2 - 3| and |4 - 3|
}

TEST(OrbitTraps, ZeroIterationsTrapNothing) {
  const TrapDistances t = DistanceEstimator(doubling(0)).trapDistances({0.5f, 0, 0}, {});
  EXPECT_EQ(t.origin, std::numeric_limits<float>::infinity());
  EXPECT_EQ(t.plane, std::numeric_limits<float>::infinity());
  EXPECT_EQ(t.point, std::numeric_limits<float>::infinity());
}

TEST(OrbitTraps, FollowTheOperatorsAndOffsetPosition) {
  FractalParams params = doubling(1);
  params.operators = {makeOperator("plane_fold", {glm::vec3(0, 1, 0)})};  // y -> |y|
  params.offsetIsPosition = true;                                         // z_1 = 2 fold(p) + p
  TrapShapes shapes;
  shapes.point = {0, 1, 0};
  const TrapDistances t = DistanceEstimator(params).trapDistances({0, -1, 0}, shapes);
  // fold(0, -1, 0) = (0, 1, 0); z_1 = (0, 2, 0) + (0, -1, 0) = (0, 1, 0): on the point.
  EXPECT_FLOAT_EQ(t.origin, 1.0f);
  EXPECT_FLOAT_EQ(t.point, 0.0f);
  EXPECT_FLOAT_EQ(t.plane, 0.0f);  // the default plane z = 0
}

TEST(CosinePalette, IsTheFormulaDecodedFromSrgb) {
  const CosinePalette palette{{0.5f, 0.4f, 0.3f}, {0.5f, 0.2f, 0.1f}, {1, 2, 0.5f}, {0, 0.25f, 0.5f}};
  // t = 0: cos(0) = 1, cos(pi/2) = 0, cos(pi) = -1.
  const glm::vec3 c = paletteColor(palette, 0.0f);
  EXPECT_NEAR(c.r, 1.0f, 1e-6f);
  EXPECT_NEAR(c.g, srgbToLinear(0.4f), 1e-6f);
  EXPECT_NEAR(c.b, srgbToLinear(0.2f), 1e-6f);
}

TEST(Gradient, StopsAreHitExactlyAndInterpolatedLinearlyBetween) {
  const GradientStop stops[] = {{0.2f, {0.1f, 0.2f, 0.3f}}, {0.5f, {1.0f, 0.0f, 0.5f}}, {1.0f, {0.0f, 1.0f, 0.0f}}};
  for (const GradientStop& stop : stops) EXPECT_EQ(gradientColor(stops, stop.at), stop.color);
  const glm::vec3 halfway = gradientColor(stops, 0.35f);  // halfway from the first to the second
  EXPECT_NEAR(halfway.r, 0.55f, 1e-6f);
  EXPECT_NEAR(halfway.g, 0.1f, 1e-6f);
  EXPECT_NEAR(halfway.b, 0.4f, 1e-6f);
  EXPECT_EQ(gradientColor(stops, 0.0f), stops[0].color);  // before the first: its colour
  EXPECT_EQ(gradientColor(stops, 1.5f), stops[2].color);  // after the last: its colour
}

TEST(Gradient, TheOrbitTrapsDominantWeightSpansZeroToOne) {
  EXPECT_NEAR(orbitTrapGradientPosition(glm::vec3(0.57735027f)), 0.0f, 1e-6f);  // all equal
  EXPECT_EQ(orbitTrapGradientPosition({0, 1, 0}), 1.0f);                        // one alone
  const float t = orbitTrapGradientPosition(glm::normalize(glm::vec3(1, 1, 0)));
  EXPECT_NEAR(t, (0.70710678f - 0.57735027f) / (1 - 0.57735027f), 1e-6f);
}

TEST(CosinePalette, RepeatsWithPeriodOneOverCAndClamps) {
  const CosinePalette palette;  // c = 1: period 1
  for (float t : {0.1f, 0.37f, 0.8f})
    for (int k : {-3, 1, 7}) {
      const glm::vec3 a = paletteColor(palette, t), b = paletteColor(palette, t + float(k));
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 2e-5f) << "t " << t << " + " << k;
    }
  const CosinePalette loud{{0.9f, 0.1f, 0.5f}, {0.5f, 0.5f, 0.0f}, {1, 1, 1}, {0, 0.5f, 0}};
  const glm::vec3 c = paletteColor(loud, 0.0f);  // 0.9 + 0.5 and 0.1 - 0.5 leave 0..1
  EXPECT_EQ(c.r, 1.0f);
  EXPECT_EQ(c.g, 0.0f);
  EXPECT_NEAR(c.b, srgbToLinear(0.5f), 1e-6f);
}

TEST(DeAmbientOcclusion, GradientLengthIsTheSlopeOfTheEstimate) {
  const DistanceEstimator de(twoPoints());
  EXPECT_NEAR(gradientLength(de, {-0.8f, 0.1f, 0.2f}, 1e-3f), 0.5f, 1e-4f);
}

TEST(DeAmbientOcclusion, FreeSpaceIsUnoccluded) {
  // On the far side of (-1, 0, 0), facing away from it, the estimate grows at its slope.
  const DistanceEstimator de(twoPoints());
  const glm::vec3 p(-1.2f, 0, 0);
  EXPECT_NEAR(deAmbientOcclusion(de, p, {-1, 0, 0}, 0.5f, {1.0f, 8, 1.0f}), 1.0f, 1e-5f);
}

TEST(DeAmbientOcclusion, FacingAnotherSurfaceOccludesByHand) {
  // From (-0.8, 0, 0) along +x, one sample at s = R / 2 = 1.2 lands on x = 0.4, 0.6 from the
  // point (1, 0, 0): DE = 0.3 against d0 = 0.1 and free space g s = 0.6, so occ = 1 - 0.2/0.6.
  const DistanceEstimator de(twoPoints());
  const glm::vec3 p(-0.8f, 0, 0), n(1, 0, 0);
  EXPECT_NEAR(deAmbientOcclusion(de, p, n, 0.5f, {2.4f, 1, 1.0f}), 1.0f / 3.0f, 1e-5f);
  EXPECT_NEAR(deAmbientOcclusion(de, p, n, 0.5f, {2.4f, 1, 0.5f}), 1.0f - 0.5f * 2.0f / 3.0f, 1e-5f);
  EXPECT_EQ(deAmbientOcclusion(de, p, n, 0.5f, {2.4f, 1, 4.0f}), 0.0f);  // clamped
  // More samples: some before the midpoint x = 0 see free space, so less occlusion, still some.
  const float many = deAmbientOcclusion(de, p, n, 0.5f, {2.4f, 16, 1.0f});
  EXPECT_GT(many, 0.5f);
  EXPECT_LT(many, 0.95f);
}

TEST(DeAmbientOcclusion, RadiusZeroStrengthZeroOrNoSlopeLeaveNoOcclusion) {
  const DistanceEstimator de(twoPoints());
  const glm::vec3 p(-0.8f, 0, 0), n(1, 0, 0);
  EXPECT_EQ(deAmbientOcclusion(de, p, n, 0.5f, {0.0f, 6, 1.0f}), 1.0f);
  EXPECT_EQ(deAmbientOcclusion(de, p, n, 0.5f, {2.4f, 6, 0.0f}), 1.0f);
  EXPECT_EQ(deAmbientOcclusion(de, p, n, 0.0f, {2.4f, 6, 1.0f}), 1.0f);
}

}  // namespace fracaleido::fractal
