// Directions on the sphere: unit length always, slerp at constant angular speed, keys exact,
// the spherical cubic C1 at keys.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "timeline/spherical.h"

namespace fracaleido::timeline {
namespace {

glm::dvec3 unitOf(double x, double y, double z) { return glm::normalize(glm::dvec3(x, y, z)); }

std::vector<DirectionKey> sweep(Interpolation interpolation) {
  return {{0, unitOf(1, 0, 0), interpolation, {}},
          {1, unitOf(0, 1, 0.2), interpolation, {}},
          {2.5, unitOf(-1, 0.3, 0), interpolation, {}},
          {3, unitOf(0, -1, -0.5), interpolation, {}}};
}

// Angular velocity (a tangent vector, radians per second) just before and after t.
glm::dvec3 angularVelocity(const DirectionCurve& curve, double t, double h) {
  return sphereLog(curve.at(t), curve.at(t + h)) / h;
}

TEST(Spherical, SlerpIsUnitLengthAtConstantAngularSpeed) {
  std::mt19937 random(5);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 50; ++trial) {
    const glm::dvec3 a = unitOf(gauss(random), gauss(random), gauss(random));
    const glm::dvec3 b = unitOf(gauss(random), gauss(random), gauss(random));
    const double omega = angleBetween(a, b);
    for (int i = 0; i <= 20; ++i) {
      const double u = i / 20.0;
      const glm::dvec3 p = slerp(a, b, u);
      ASSERT_NEAR(glm::length(p), 1.0, 1e-14);
      // Angle covered is proportional to u: constant angular speed.
      ASSERT_NEAR(angleBetween(a, p), u * omega, 1e-9) << "trial " << trial << " u " << u;
      ASSERT_NEAR(angleBetween(p, b), (1 - u) * omega, 1e-9);
    }
  }
  EXPECT_EQ(slerp(unitOf(1, 0, 0), unitOf(0, 1, 0), 0), unitOf(1, 0, 0));
  EXPECT_EQ(slerp(unitOf(1, 0, 0), unitOf(0, 1, 0), 1), unitOf(0, 1, 0));
}

TEST(Spherical, LogAndExpAreInverse) {
  const glm::dvec3 base = unitOf(1, 2, 3), target = unitOf(-2, 0.5, 1);
  const glm::dvec3 v = sphereLog(base, target);
  EXPECT_NEAR(glm::dot(v, base), 0, 1e-15) << "a tangent vector";
  EXPECT_NEAR(glm::length(v), angleBetween(base, target), 1e-15);
  const glm::dvec3 back = sphereExp(base, v);
  EXPECT_NEAR(glm::length(back - target), 0, 1e-14);
}

TEST(Spherical, EveryInterpolationStaysUnitAndPassesThroughItsKeys) {
  for (Interpolation interpolation : {Interpolation::Step, Interpolation::Linear, Interpolation::Smooth,
                                      Interpolation::CatmullRom, Interpolation::Monotone}) {
    for (Extrapolation extrapolation : {Extrapolation::Hold, Extrapolation::Linear, Extrapolation::Loop}) {
      const std::vector<DirectionKey> keys = sweep(interpolation);
      const DirectionCurve curve(keys, extrapolation);
      for (size_t k = 0; k + 1 < keys.size(); ++k) EXPECT_EQ(curve.at(keys[k].time), keys[k].direction);
      for (int i = -100; i <= 500; ++i) ASSERT_NEAR(glm::length(curve.at(i / 100.0)), 1.0, 1e-12) << i;
    }
  }
}

TEST(Spherical, LinearTurnsAtConstantAngularSpeedWithinASegment) {
  const DirectionCurve curve(sweep(Interpolation::Linear), Extrapolation::Hold);
  const double total = angleBetween(unitOf(0, 1, 0.2), unitOf(-1, 0.3, 0));
  for (int i = 0; i <= 10; ++i) {
    const double t = 1 + 1.5 * i / 10;
    EXPECT_NEAR(angleBetween(unitOf(0, 1, 0.2), curve.at(t)), total * i / 10, 1e-9);
  }
}

TEST(Spherical, CatmullRomIsC1AtInnerKeys) {
  for (Interpolation interpolation : {Interpolation::CatmullRom, Interpolation::Monotone}) {
    const DirectionCurve curve(sweep(interpolation), Extrapolation::Hold);
    for (double key : {1.0, 2.5}) {
      const glm::dvec3 before = angularVelocity(curve, key - 1e-5, 1e-5);
      const glm::dvec3 after = angularVelocity(curve, key, 1e-5);
      EXPECT_NEAR(glm::length(before - after), 0, 1e-3 * glm::length(after)) << "key at " << key;
    }
  }
  // At rest at the end keys with hold.
  const DirectionCurve held(sweep(Interpolation::CatmullRom), Extrapolation::Hold);
  EXPECT_NEAR(glm::length(angularVelocity(held, 0, 1e-6)), 0, 1e-4);
}

TEST(Spherical, OutsideTheKeys) {
  const std::vector<DirectionKey> keys = sweep(Interpolation::Linear);
  EXPECT_EQ(DirectionCurve(keys, Extrapolation::Hold).at(-1), keys.front().direction);
  EXPECT_EQ(DirectionCurve(keys, Extrapolation::Hold).at(10), keys.back().direction);
  // Linear keeps turning along the last arc at the last segment's angular speed.
  const DirectionCurve linear(keys, Extrapolation::Linear);
  const double speed = angleBetween(keys[2].direction, keys[3].direction) / 0.5;
  EXPECT_NEAR(angleBetween(keys[3].direction, linear.at(3.1)), speed * 0.1, 1e-9);
  const DirectionCurve loop(keys, Extrapolation::Loop);
  EXPECT_NEAR(glm::length(loop.at(3.7) - loop.at(0.7)), 0, 1e-12);
}

}  // namespace
}  // namespace fracaleido::timeline
