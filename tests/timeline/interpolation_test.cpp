// Property tests of the number curves: through the keys, monotone stays in range, catmull_rom
// is C1, step holds, extrapolation as documented, hand-computed values of each interpolation.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "timeline/interpolation.h"

namespace fracaleido::timeline {
namespace {

constexpr Interpolation kAll[] = {Interpolation::Step,   Interpolation::Linear,     Interpolation::Smooth,
                                  Interpolation::Bezier, Interpolation::CatmullRom, Interpolation::Monotone};

// Keys at uneven times with values that go up and down.
std::vector<ScalarKey> zigzag(Interpolation interpolation, Ease ease = {}) {
  const double times[] = {0, 0.4, 1.5, 1.8, 3.0, 4.1};
  const double values[] = {1, 3, 2, 2, 5, -1};
  std::vector<ScalarKey> keys;
  for (size_t i = 0; i < std::size(times); ++i) keys.push_back({times[i], values[i], interpolation, ease, {}, {}});
  return keys;
}

std::vector<ScalarKey> randomKeys(std::mt19937& random, Interpolation interpolation, size_t count) {
  std::uniform_real_distribution<double> gap(0.05, 2.0), value(-10, 10);
  std::vector<ScalarKey> keys;
  double t = gap(random) - 1;
  for (size_t i = 0; i < count; ++i) {
    keys.push_back({t, value(random), interpolation, {}, {}, {}});
    t += gap(random);
  }
  return keys;
}

// One-sided derivatives at t, second-order differences (error ~h^2, not ~h: short segments
// curve sharply).
double slopeBefore(const ScalarCurve& c, double t, double h = 1e-5) {
  return (3 * c.at(t) - 4 * c.at(t - h) + c.at(t - 2 * h)) / (2 * h);
}
double slopeAfter(const ScalarCurve& c, double t, double h = 1e-5) {
  return (-3 * c.at(t) + 4 * c.at(t + h) - c.at(t + 2 * h)) / (2 * h);
}

TEST(Interpolation, EveryInterpolationPassesThroughItsKeysExactly) {
  std::mt19937 random(7);
  for (Interpolation interpolation : kAll) {
    for (Extrapolation extrapolation : {Extrapolation::Hold, Extrapolation::Linear}) {
      for (const Ease& ease : {Ease{}, Ease{EaseCurve::Elastic, EaseDirection::InOut}}) {
        std::vector<ScalarKey> keys = randomKeys(random, interpolation, 7);
        for (ScalarKey& k : keys) k.ease = ease;
        const ScalarCurve curve(keys, extrapolation);
        for (const ScalarKey& k : keys)
          EXPECT_EQ(curve.at(k.time), k.value)
              << kInterpolationNames[static_cast<size_t>(interpolation)] << " at " << k.time;
      }
    }
  }
}

TEST(Interpolation, StepHoldsUntilTheNextKey) {
  const ScalarCurve curve(zigzag(Interpolation::Step), Extrapolation::Hold);
  EXPECT_EQ(curve.at(0.0), 1);
  EXPECT_EQ(curve.at(0.3999), 1);
  EXPECT_EQ(curve.at(0.4), 3);
  EXPECT_EQ(curve.at(1.4999), 3);
  EXPECT_EQ(curve.at(4.0999), 5);
}

TEST(Interpolation, HandComputedValuesOnOneSegment) {
  // Keys 0 s: 2 and 2 s: 6, at t = 0.5 s (u = 0.25).
  const auto at = [](Interpolation interpolation, Ease ease = {}) {
    return ScalarCurve({{0, 2, interpolation, ease, {}, {}}, {2, 6, interpolation, {}, {}, {}}}, Extrapolation::Hold)
        .at(0.5);
  };
  EXPECT_DOUBLE_EQ(at(Interpolation::Step), 2);
  EXPECT_DOUBLE_EQ(at(Interpolation::Linear), 3);
  EXPECT_DOUBLE_EQ(at(Interpolation::Smooth), 2 + 4 * (3 * 0.0625 - 2 * 0.015625));  // smoothstep(0.25) = 0.15625
  // Two keys with hold: catmull_rom's end tangents are 0, so it is smooth.
  EXPECT_DOUBLE_EQ(at(Interpolation::CatmullRom), at(Interpolation::Smooth));
  // monotone's end tangents are the secant (2 per second): a straight line.
  EXPECT_DOUBLE_EQ(at(Interpolation::Monotone), 3);
  EXPECT_DOUBLE_EQ(at(Interpolation::Linear, {EaseCurve::Quad, EaseDirection::In}), 2 + 4 * 0.0625);
  EXPECT_DOUBLE_EQ(at(Interpolation::Linear, {EaseCurve::Quad, EaseDirection::Out}), 2 + 4 * (1 - 0.75 * 0.75));
}

TEST(Interpolation, CatmullRomTangentsAreTimeAwareFiniteDifferences) {
  // Keys (0, 0), (1, 1), (3, 5): the middle tangent is (5 - 0) / (3 - 0) = 5/3 per second.
  const ScalarCurve curve({{0, 0, Interpolation::CatmullRom, {}, {}, {}},
                           {1, 1, Interpolation::CatmullRom, {}, {}, {}},
                           {3, 5, Interpolation::CatmullRom, {}, {}, {}}},
                          Extrapolation::Hold);
  // Segment 1 -> 3 at u = 0.5: hermite(1, 5, m0 = 5/3, m1 = 0, h = 2) = 0.5 + 0.25*2*5/3 + 2.5.
  EXPECT_NEAR(curve.at(2.0), 0.5 * 1 + 0.125 * 2 * (5.0 / 3) + 0.5 * 5 - 0.125 * 2 * 0, 1e-12);
  EXPECT_NEAR(slopeAfter(curve, 1.0), 5.0 / 3, 1e-6);
}

TEST(Interpolation, CatmullRomIsC1AtEveryKey) {
  std::mt19937 random(11);
  for (Extrapolation extrapolation : {Extrapolation::Hold, Extrapolation::Linear}) {
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<ScalarKey> keys = randomKeys(random, Interpolation::CatmullRom, 6);
      const ScalarCurve curve(keys, extrapolation);
      // Inner keys, and (with the extrapolation) the end keys too.
      for (const ScalarKey& k : keys) {
        const double before = slopeBefore(curve, k.time), after = slopeAfter(curve, k.time);
        EXPECT_NEAR(before, after, 1e-3 * std::max(1.0, std::abs(after))) << "key at " << k.time;
      }
    }
  }
  // With hold the curve comes to rest at the end keys (C1 into the held value).
  const ScalarCurve held(zigzag(Interpolation::CatmullRom), Extrapolation::Hold);
  EXPECT_NEAR(slopeAfter(held, 0.0), 0, 1e-5);
  EXPECT_NEAR(slopeBefore(held, 4.1), 0, 1e-5);
}

TEST(Interpolation, MonotoneNeverLeavesTheRangeOfItsNeighbouringKeys) {
  std::mt19937 random(3);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<ScalarKey> keys = randomKeys(random, Interpolation::Monotone, 8);
    const ScalarCurve curve(keys, Extrapolation::Hold);
    for (size_t i = 0; i + 1 < keys.size(); ++i) {
      const double lo = std::min(keys[i].value, keys[i + 1].value), hi = std::max(keys[i].value, keys[i + 1].value);
      double previous = keys[i].value;
      const bool rising = keys[i + 1].value >= keys[i].value;
      for (int s = 1; s < 100; ++s) {
        const double v = curve.at(keys[i].time + (keys[i + 1].time - keys[i].time) * s / 100);
        ASSERT_GE(v, lo - 1e-12) << "trial " << trial << " segment " << i;
        ASSERT_LE(v, hi + 1e-12) << "trial " << trial << " segment " << i;
        ASSERT_TRUE(rising ? v >= previous - 1e-12 : v <= previous + 1e-12) << "monotone within the segment";
        previous = v;
      }
    }
  }
}

TEST(Interpolation, CatmullRomOvershootsWhereMonotoneDoesNot) {
  // 0, 0, 1, 1: catmull_rom dips below 0 before rising; monotone stays flat then rises.
  const auto keys = [](Interpolation i) {
    return std::vector<ScalarKey>{
        {0, 0, i, {}, {}, {}}, {1, 0, i, {}, {}, {}}, {2, 1, i, {}, {}, {}}, {3, 1, i, {}, {}, {}}};
  };
  const ScalarCurve catmull(keys(Interpolation::CatmullRom), Extrapolation::Hold);
  const ScalarCurve monotone(keys(Interpolation::Monotone), Extrapolation::Hold);
  EXPECT_GT(catmull.at(2.5), 1.0);
  EXPECT_EQ(monotone.at(2.5), 1.0);
  EXPECT_EQ(monotone.at(0.5), 0.0);
}

TEST(Interpolation, BezierWithoutHandlesIsCatmullRom) {
  const ScalarCurve bezier(zigzag(Interpolation::Bezier), Extrapolation::Hold);
  const ScalarCurve catmull(zigzag(Interpolation::CatmullRom), Extrapolation::Hold);
  for (int i = 0; i <= 410; ++i) EXPECT_NEAR(bezier.at(i / 100.0), catmull.at(i / 100.0), 1e-9) << i;
}

TEST(Interpolation, BezierHandlesShapeTheCurveWhichStaysAFunctionOfTime) {
  // Flat handles a third of the way: exactly smoothstep (a cubic Bezier with those handles is
  // Hermite with zero tangents).
  const ScalarCurve flat(
      {{0, 0, Interpolation::Bezier, {}, {}, Handle{1, 0}}, {3, 1, Interpolation::Linear, {}, Handle{-1, 0}, {}}},
      Extrapolation::Hold);
  EXPECT_NEAR(flat.at(0.75), 3 * 0.0625 - 2 * 0.015625, 1e-12);
  // Handles that reach past each other in time are shortened: x(s) stays increasing, so every
  // time has one value and the curve is continuous.
  const ScalarCurve tangled(
      {{0, 0, Interpolation::Bezier, {}, {}, Handle{5, 4}}, {1, 1, Interpolation::Linear, {}, Handle{-5, -4}, {}}},
      Extrapolation::Hold);
  double previous = 0;
  for (int i = 1; i <= 1000; ++i) {
    const double v = tangled.at(i / 1000.0);
    EXPECT_LT(std::abs(v - previous), 0.05) << "no jumps at " << i;
    previous = v;
  }
}

TEST(Interpolation, OutsideTheKeysHoldContinueOrLoop) {
  const std::vector<ScalarKey> keys = zigzag(Interpolation::Linear);
  const ScalarCurve hold(keys, Extrapolation::Hold), linear(keys, Extrapolation::Linear),
      loop(keys, Extrapolation::Loop);
  EXPECT_EQ(hold.at(-5), 1);
  EXPECT_EQ(hold.at(100), -1);
  // The line through the first two keys (slope 2 / 0.4 = 5) and the last two (slope -6 / 1.1).
  EXPECT_NEAR(linear.at(-1), 1 - 5, 1e-12);
  EXPECT_NEAR(linear.at(5.1), -1 - 6 / 1.1, 1e-12);
  // Period 4.1 s: t and t + 4.1 k show the same value; the last key's time is the first key's.
  for (double t : {0.1, 0.9, 2.2, 3.9}) {
    EXPECT_NEAR(loop.at(t + 4.1), loop.at(t), 1e-9) << t;
    EXPECT_NEAR(loop.at(t - 8.2), loop.at(t), 1e-9) << t;
  }
  EXPECT_EQ(loop.at(4.1), 1);
  EXPECT_TRUE(std::isfinite(hold.at(std::nan(""))));
}

TEST(Interpolation, LoopWrapsNeighboursSoASeamlessLoopIsC1) {
  // A closed loop (last value = first): catmull_rom's tangent at the seam uses the keys on
  // both sides of it.
  const std::vector<ScalarKey> keys = {{0, 0, Interpolation::CatmullRom, {}, {}, {}},
                                       {1, 2, Interpolation::CatmullRom, {}, {}, {}},
                                       {2.5, -1, Interpolation::CatmullRom, {}, {}, {}},
                                       {4, 0, Interpolation::CatmullRom, {}, {}, {}}};
  const ScalarCurve loop(keys, Extrapolation::Loop);
  EXPECT_NEAR(slopeBefore(loop, 4.0), slopeAfter(loop, 4.0), 1e-4);
  EXPECT_NEAR(slopeAfter(loop, 0.0), (2.0 - (-1.0)) / (1.0 - (2.5 - 4.0)), 1e-4);
}

TEST(Interpolation, OneKeyIsAConstant) {
  const ScalarCurve one({{2, 7, Interpolation::CatmullRom, {}, {}, {}}}, Extrapolation::Linear);
  EXPECT_EQ(one.at(-3), 7);
  EXPECT_EQ(one.at(9), 7);
}

TEST(Interpolation, FindSegmentAndLoopTime) {
  const double times[] = {0, 1, 3};
  EXPECT_EQ(findSegment(times, 0).index, 0u);
  EXPECT_EQ(findSegment(times, 1).index, 1u);
  EXPECT_DOUBLE_EQ(findSegment(times, 2).u, 0.5);
  EXPECT_DOUBLE_EQ(loopTime(7.5, 1, 3), 1.5);
  EXPECT_DOUBLE_EQ(loopTime(-0.5, 1, 3), 1.5);
  EXPECT_DOUBLE_EQ(loopTime(3, 1, 3), 1);
}

}  // namespace
}  // namespace fracaleido::timeline
