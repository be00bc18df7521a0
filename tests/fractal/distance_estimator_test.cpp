#include "fractal/distance_estimator.h"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace fracaleido::fractal {
namespace {

FractalParams devilsHedron(int iterations = 12) {
  FractalParams params;
  params.iterations = iterations;
  params.scale = 2;
  params.offset = {-1, -1, -1};
  params.operators = {makeOperator("plane_fold", {glm::normalize(glm::vec3(0.71f, 0.71f, 0))}),
                      makeOperator("plane_fold", {glm::normalize(glm::vec3(0.71f, 0, 0.71f))}),
                      makeOperator("plane_fold", {glm::normalize(glm::vec3(0, 0.71f, 0.71f))}),
                      makeOperator("sphere_fold", {0.25f, 1.0f})};
  return params;
}

}  // namespace

TEST(DistanceEstimator, FollowsTheSeedLoopByHand) {
  // One iteration, scale 3, offset (1,0,0), no operators: p = 3p + o, dr = 3 + 1.
  FractalParams params;
  params.iterations = 1;
  params.scale = 3;
  params.offset = {1, 0, 0};
  const DistanceEstimator de(params);
  EXPECT_FLOAT_EQ(de({1, 2, 2}), glm::length(glm::vec3(4, 6, 6)) / 4.0f);
  // Negative scale: dr uses |scale|.
  params.scale = -3;
  EXPECT_FLOAT_EQ(DistanceEstimator(params)({1, 2, 2}), glm::length(glm::vec3(-2, -6, -6)) / 4.0f);
}

TEST(DistanceEstimator, AnOperatorWithARangeAppliesInItsIterationsOnly) {
  // translate by (1, 0, 0) in iteration 1 only, scale 2, no offset, three iterations:
  // p -> 2p -> 2(2p + t) -> 2(2(2p + t)) = 8p + 4t; dr = ((1*2+1)*2+1)*2+1 = 15 either way.
  FractalParams params;
  params.iterations = 3;
  params.scale = 2;
  params.offset = {0, 0, 0};
  Operator move = makeOperator("translate", {glm::vec3(1, 0, 0)});
  move.iterations = {1, 1};
  params.operators = {move};
  const glm::vec3 p(0.25f, 0.5f, -0.5f);
  EXPECT_FLOAT_EQ(DistanceEstimator(params)(p), glm::length(8.0f * p + glm::vec3(4, 0, 0)) / 15.0f);
  // In every iteration: p -> 2(p + t) thrice = 8p + (8 + 4 + 2) t.
  params.operators[0].iterations = {};
  EXPECT_FLOAT_EQ(DistanceEstimator(params)(p), glm::length(8.0f * p + glm::vec3(14, 0, 0)) / 15.0f);
  // A range past the last iteration: never applied, the loop alone.
  params.operators[0].iterations = {3, 7};
  EXPECT_FLOAT_EQ(DistanceEstimator(params)(p), glm::length(8.0f * p) / 15.0f);
}

TEST(DistanceEstimator, OffsetPositionUsesTheEstimatedPoint) {
  FractalParams params;
  params.iterations = 2;
  params.scale = 2;
  params.offsetIsPosition = true;
  const DistanceEstimator de(params);
  // p1 = 2p + p = 3p, p2 = 2 p1 + p = 7p; dr: 1 -> 3 -> 7.
  const glm::vec3 p(0.5f, -1, 2);
  EXPECT_FLOAT_EQ(de(p), glm::length(7.0f * p) / 7.0f);
}

TEST(DistanceEstimator, SphereFoldFeedsTheDerivative) {
  FractalParams params;
  params.iterations = 1;
  params.scale = 2;
  params.offset = {0, 0, 0};
  params.operators = {makeOperator("sphere_fold", {0.25f, 1.0f})};
  const DistanceEstimator de(params);
  // |p|^2 = 0.01 < 0.25: p *= 4, dr = 4; then p *= 2, dr = 4*2 + 1.
  EXPECT_FLOAT_EQ(de({0.1f, 0, 0}), 0.8f / 9.0f);
}

TEST(DistanceEstimator, DevilsHedronEstimateIsConservativeAndLinearFarAway) {
  const DistanceEstimator de(devilsHedron());
  // dr grows like 2 * 2^n while |p| grows like 2^n |p0|, so far away the estimate is about
  // half the distance: a lower bound (never overshoots the surface), growing linearly.
  const float at20 = de({0, 0, 20});
  const float at40 = de({0, 0, 40});
  EXPECT_GT(at20, 8.0f);
  EXPECT_LT(at20, 20.0f);
  EXPECT_NEAR(at40 / at20, 2.0f, 0.1f);
  EXPECT_LT(de({0, 0, 5}), at20);
}

TEST(March, HitsAPointFractalExactlyWhereTheConeSaysSo) {
  // Zero iterations: DE = |p|, a single point at the origin.
  FractalParams params;
  params.iterations = 0;
  const DistanceEstimator de(params);
  const MarchResult result = march(de, {0, 0, 5}, {0, 0, -1}, {100, 30, 0.01f});
  ASSERT_TRUE(result.hit);
  EXPECT_FLOAT_EQ(result.t, 5.0f);  // one step of exactly 5, then DE 0 < 5*0.01
  EXPECT_EQ(result.steps, 2);
}

TEST(March, MissesBeyondMaxDistanceOrWhenStepsRunOut) {
  FractalParams params;
  params.iterations = 0;
  const DistanceEstimator de(params);
  const MarchResult away = march(de, {0, 0, 5}, {0, 0, 1}, {100, 30, 0.01f});
  EXPECT_FALSE(away.hit);
  EXPECT_GT(away.t, 30.0f);
  const MarchResult grazing = march(de, {0, 0.1f, 5}, {0, 0, -1}, {3, 30, 1e-6f});
  EXPECT_FALSE(grazing.hit);
  EXPECT_EQ(grazing.steps, 3);
}

TEST(March, DevilsHedronIsHitFromTheFrontAndNormalFacesTheCamera) {
  const DistanceEstimator de(devilsHedron());
  const MarchResult result = march(de, {0, 0, 3.2f}, {0, 0, -1}, {200, 28.2f, 0.001f});
  ASSERT_TRUE(result.hit);
  EXPECT_GT(result.t, 1.0f);
  EXPECT_LT(result.t, 3.2f);
  const glm::vec3 n = de.normal(glm::vec3(0, 0, 3.2f - result.t), normalStep(result.t, 0.001f));
  EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  EXPECT_GT(n.z, 0.0f);
}

TEST(March, OverRelaxationFallsBackWhereTheSpheresDoNotOverlap) {
  // DE = |p| (zero iterations), straight at the point: the relaxed step lands 0.5 * 5 past it,
  // where the sphere (2.5) and the previous one (5) only touch: no margin for the hit shell,
  // so back to t = 5, where the plain march stops too. Three evaluations instead of two.
  FractalParams params;
  params.iterations = 0;
  const DistanceEstimator de(params);
  const MarchResult relaxed = march(de, {0, 0, 5}, {0, 0, -1}, {100, 30, 0.01f, 1.5f});
  ASSERT_TRUE(relaxed.hit);
  EXPECT_FLOAT_EQ(relaxed.t, 5.0f);
  EXPECT_EQ(relaxed.steps, 3);
}

TEST(March, OverRelaxationKeepsTheDevilsHedronWithFewerSteps) {
  // A 64x36 grid of rays over the Devils Hedron from (0, 0, 3.2), plain and relaxed.
  const DistanceEstimator de(devilsHedron());
  const glm::vec3 origin(0, 0, 3.2f);
  int plainSteps = 0, relaxedSteps = 0, hits = 0, maskDiffers = 0, depthAgrees = 0, both = 0;
  for (int y = 0; y < 36; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::vec3 dir = glm::normalize(glm::vec3((float(x) - 31.5f) / 40.0f, (float(y) - 17.5f) / 40.0f, -1.0f));
      const MarchResult plain = march(de, origin, dir, {200, 28.2f, 0.01f, 1.0f});
      const MarchResult relaxed = march(de, origin, dir, {200, 28.2f, 0.01f, kOverRelaxation});
      plainSteps += plain.steps;
      relaxedSteps += relaxed.steps;
      hits += plain.hit;
      maskDiffers += plain.hit != relaxed.hit;
      if (!plain.hit || !relaxed.hit) continue;
      ++both;
      depthAgrees += std::abs(relaxed.t - plain.t) <= 0.01f * plain.t;  // one hit threshold
    }
  EXPECT_GT(hits, 300);
  EXPECT_LE(maskDiffers, 5);  // 0.2 % of 2304
  EXPECT_GE(double(depthAgrees), 0.99 * double(both));
  EXPECT_LT(double(relaxedSteps), 0.92 * double(plainSteps));
}

TEST(BoundingRadius, NothingOutsideItIsAHit) {
  // Points on spheres from the radius out to 4x it, for stacks with every operator kind:
  // the DE never falls below the largest hit threshold it was computed for.
  FractalParams boxed = devilsHedron();
  boxed.operators.insert(
      boxed.operators.begin() + 3,
      {makeOperator("rotation", {glm::normalize(glm::vec3(1, 1, 0)), 30.0f}), makeOperator("box_fold", {0.5f})});
  FractalParams negative = devilsHedron(8);
  negative.scale = -2.5f;
  negative.offset = {0.5f, -2, 1};
  // The Menger sponge's list (its translations and an offset plane), and a translation in some
  // iterations only.
  FractalParams menger;
  menger.iterations = 8;
  menger.scale = 3;
  menger.offset = {-2, -2, -2};
  for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)})
    menger.operators.push_back(makeOperator("plane_fold", {n}));
  for (const glm::vec3 n : {glm::vec3(1, -1, 0), glm::vec3(1, 0, -1), glm::vec3(0, 1, -1)})
    menger.operators.push_back(makeOperator("plane_fold", {glm::normalize(n)}));
  menger.operators.push_back(makeOperator("plane_fold", {glm::vec3(0, 0, 1), 1.0f / 3.0f}));
  FractalParams shifted = devilsHedron(10);
  shifted.operators.push_back(makeOperator("translate", {glm::vec3(0.8f, -0.3f, 0.5f)}));
  shifted.operators.back().iterations = {0, 2};
  shifted.operators.push_back(makeOperator("plane_fold", {glm::normalize(glm::vec3(1, 1, 1)), -0.4f}));
  const float threshold = 0.2f;
  for (const FractalParams& params : {devilsHedron(), devilsHedron(25), boxed, negative, menger, shifted}) {
    const DistanceEstimator de(params);
    const float radius = boundingRadius(params, threshold);
    ASSERT_GT(radius, 0.0f);
    float smallest = 1e30f;
    for (int i = 0; i < 2000; ++i) {
      const float u = float(i) * 0.618034f, v = float(i % 97) / 97.0f;
      const glm::vec3 dir(std::cos(6.2831853f * u) * std::sqrt(1 - (2 * v - 1) * (2 * v - 1)),
                          std::sin(6.2831853f * u) * std::sqrt(1 - (2 * v - 1) * (2 * v - 1)), 2 * v - 1);
      smallest = std::min(smallest, de(radius * (1.0f + 3.0f * float(i % 7) / 6.0f) * dir));
    }
    EXPECT_GE(smallest, threshold) << "radius " << radius;
  }
  // The Devils Hedron: R0 = |offset| / (2 - 1), plus threshold * 2 / (2 - 1), plus the margin.
  EXPECT_NEAR(boundingRadius(devilsHedron(), 0.01f), (std::sqrt(3.0f) + 0.02f) * 1.01f + 1e-3f, 1e-5f);
  FractalParams julia = devilsHedron();
  julia.offsetIsPosition = true;
  EXPECT_EQ(boundingRadius(julia, 0.01f), 0.0f);  // no bound known
  julia = devilsHedron();
  julia.scale = 0.9f;
  EXPECT_EQ(boundingRadius(julia, 0.01f), 0.0f);
}

TEST(March, InsideTheBoundingSphereOnly) {
  const DistanceEstimator de(devilsHedron());
  const float radius = boundingRadius(devilsHedron(), 28.2f * 0.001f);
  // Past the sphere: no steps, a miss.
  const MarchResult away = march(de, {0, 0, 3.2f}, {0, 0, 1}, {200, 28.2f, 0.001f, 1.0f, radius});
  EXPECT_FALSE(away.hit);
  EXPECT_EQ(away.steps, 0);
  // Towards the fractal: the same hit as the unbounded march, in fewer steps.
  const MarchResult plain = march(de, {0, 0, 3.2f}, {0, 0, -1}, {200, 28.2f, 0.001f});
  const MarchResult bounded = march(de, {0, 0, 3.2f}, {0, 0, -1}, {200, 28.2f, 0.001f, 1.0f, radius});
  ASSERT_TRUE(bounded.hit);
  EXPECT_NEAR(bounded.t, plain.t, 0.002f * plain.t);
  EXPECT_LE(bounded.steps, plain.steps);
}

TEST(OrbitTrap, WeightsAreUnitAndNonNegative) {
  const DistanceEstimator de(devilsHedron());
  for (glm::vec3 p : {glm::vec3(0.3f, -0.2f, 0.9f), glm::vec3(-1, 0.5f, 0.25f), glm::vec3(0, 0, 1)}) {
    const glm::vec3 w = de.orbitTrapWeights(p);
    EXPECT_NEAR(glm::length(w), 1.0f, 1e-5f);
    EXPECT_GE(w.x, 0.0f);
    EXPECT_GE(w.y, 0.0f);
    EXPECT_GE(w.z, 0.0f);
  }
  EXPECT_EQ(de.orbitTrapWeights({0, 0, 0}), glm::vec3(0.57735027f));
}

TEST(OrbitTrap, WithoutOperatorsIsTheSphericalCoordinates) {
  FractalParams params;
  const DistanceEstimator de(params);
  // hit (0, 0, 1.25): q = (0, 0, 1), r = 1, theta = 0, phi = 0 -> p = (0, 0, 1).
  const glm::vec3 w = de.orbitTrapWeights({0, 0, 1.25f});
  EXPECT_NEAR(w.x, 0, 1e-6f);
  EXPECT_NEAR(w.y, 0, 1e-6f);
  EXPECT_NEAR(w.z, 1, 1e-6f);
}

}  // namespace fracaleido::fractal

namespace fracaleido::fractal {
namespace {

// Operators the registry does not have, as a new one would be written: one that moves p
// (its NormBound says by how much), and one that promises nothing.
constexpr ParamSpec kShiftParams[] = {{.key = "offset",
                                       .kind = ParamKind::Vector,
                                       .required = true,
                                       .defaultValue = {0, 0, 0},
                                       .meaning = "p += offset"}};
const OperatorDescriptor kShift{.name = "test_shift",
                                .params = kShiftParams,
                                .pack =
                                    [](const OperatorValues& v) {
                                      return PackedOperator{glm::vec4(v[0], 0), glm::vec4(0), glm::vec4(0)};
                                    },
                                .apply = [](const PackedOperator& d, glm::vec3& p, float&) { p += glm::vec3(d[0]); },
                                .bound = [](const OperatorValues& v) -> std::optional<NormBound> {
                                  return NormBound{glm::length(v[0]), 0};
                                },
                                .flops = {3, 3}};
const OperatorDescriptor kUnbounded{
    .name = "test_unbounded",
    .params = kShiftParams,
    .pack = kShift.pack,
    .apply = kShift.apply,
    .bound = [](const OperatorValues&) -> std::optional<NormBound> { return std::nullopt; },
    .flops = {3, 3}};

}  // namespace

// The bounding sphere reads each operator's NormBound: a translation's shrink grows the
// sphere (a radius that assumed |p| kept would cut real geometry off), and an operator with
// no bound leaves the march without one.
TEST(BoundingRadius, ReadsEachOperatorsNormBound) {
  FractalParams shifted = devilsHedron();
  shifted.operators.push_back(makeOperator(kShift, {glm::vec3(0.9f, -0.6f, 0.4f)}));
  const float threshold = 0.05f;
  const float radius = boundingRadius(shifted, threshold);
  EXPECT_GT(radius, boundingRadius(devilsHedron(), threshold) + 1.0f);
  const DistanceEstimator de(shifted);
  float smallest = 1e30f;
  for (int i = 0; i < 4000; ++i) {
    const float u = float(i) * 0.618034f, v = float(i % 89) / 89.0f;
    const float ring = std::sqrt(1 - (2 * v - 1) * (2 * v - 1));
    const glm::vec3 dir(std::cos(6.2831853f * u) * ring, std::sin(6.2831853f * u) * ring, 2 * v - 1);
    smallest = std::min(smallest, de(radius * dir));
  }
  EXPECT_GE(smallest, threshold);
  // p -> 2 (p + c) has its fixed point at -2c, a hit however far out c puts it: the sphere
  // computed as if the shift kept |p| (its NormBound with no shrink) would cut it off.
  FractalParams fixedPoint;
  fixedPoint.iterations = 20;
  fixedPoint.scale = 2;
  fixedPoint.offset = {0, 0, 0};
  const glm::vec3 c(1.5f, 0, 0);
  fixedPoint.operators = {makeOperator(kShift, {c})};
  EXPECT_LT(DistanceEstimator(fixedPoint)(-2.0f * c), threshold);
  EXPECT_GT(boundingRadius(fixedPoint, threshold), glm::length(2.0f * c));
  FractalParams keptNorm = fixedPoint;
  keptNorm.operators = {makeOperator(kShift, {glm::vec3(0)})};
  EXPECT_LT(boundingRadius(keptNorm, threshold), glm::length(2.0f * c));
  FractalParams unbounded = devilsHedron();
  unbounded.operators.push_back(makeOperator(kUnbounded, {glm::vec3(0.1f, 0, 0)}));
  EXPECT_EQ(boundingRadius(unbounded, threshold), 0.0f);
}

}  // namespace fracaleido::fractal
