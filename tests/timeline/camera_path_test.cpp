// Camera paths: centripetal catmull_rom through the keys, C1 in time, at rest at the ends with
// hold; the arc-length re-timing moves at constant speed.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "timeline/camera_path.h"

namespace fracaleido::timeline {
namespace {

// A fly-through with uneven key spacing in time and in space, and a sharp turn.
std::vector<VectorKey> flight(Interpolation interpolation = Interpolation::CatmullRom) {
  const double times[] = {0, 1, 1.5, 4, 5};
  const glm::dvec3 points[] = {{-3, -2, 1}, {-1, -1.5, 0.8}, {-0.6, -0.2, 0.5}, {0.3, 0.1, 0.2}, {2, 2, 2}};
  std::vector<VectorKey> keys;
  for (size_t i = 0; i < std::size(times); ++i) keys.push_back({times[i], points[i], interpolation, {}, {}, {}});
  return keys;
}

glm::dvec3 velocity(const PointCurve& c, double t, double h) { return (c.at(t + h) - c.at(t)) / h; }

TEST(CameraPath, CentripetalCatmullRomPassesThroughTheKeysAtTheirTimes) {
  const std::vector<VectorKey> keys = flight();
  for (Extrapolation e : {Extrapolation::Hold, Extrapolation::Linear}) {
    const PointCurve curve(keys, e);
    for (const VectorKey& k : keys) EXPECT_EQ(curve.at(k.time), k.value) << k.time;
  }
}

TEST(CameraPath, CatmullRomIsC1InTimeAtInnerKeys) {
  const PointCurve curve(flight(), Extrapolation::Hold);
  for (double key : {1.0, 1.5, 4.0}) {
    const glm::dvec3 before = velocity(curve, key - 1e-6, 1e-6), after = velocity(curve, key, 1e-6);
    EXPECT_NEAR(glm::length(before - after), 0, 1e-3 * glm::length(after)) << "key at " << key;
    EXPECT_GT(glm::length(after), 0.01) << "the camera does not stop at inner keys";
  }
}

TEST(CameraPath, WithHoldTheCameraStartsAndEndsAtRest) {
  const PointCurve curve(flight(), Extrapolation::Hold);
  EXPECT_NEAR(glm::length(velocity(curve, 0, 1e-6)), 0, 1e-4);
  EXPECT_NEAR(glm::length(velocity(curve, 5 - 1e-6, 1e-6)), 0, 1e-4);
  // With linear extrapolation it keeps the end segment's velocity, on and on.
  const PointCurve linear(flight(), Extrapolation::Linear);
  const glm::dvec3 secant = (glm::dvec3(2, 2, 2) - glm::dvec3(0.3, 0.1, 0.2)) / 1.0;
  EXPECT_NEAR(glm::length(velocity(linear, 5 - 1e-6, 1e-6) - secant), 0, 1e-4);
  EXPECT_NEAR(glm::length(linear.at(6) - (glm::dvec3(2, 2, 2) + secant)), 0, 1e-12);
}

TEST(CameraPath, CentripetalDoesNotOvershootATightCornerLikeUniform) {
  // Keys close together then far apart: the uniform (time-aware) spline loops past the corner;
  // the centripetal one stays near the polygon. Measured by the furthest x reached.
  std::vector<VectorKey> keys = {{0, {0, 0, 0}, Interpolation::CatmullRom, {}, {}, {}},
                                 {1, {1, 0, 0}, Interpolation::CatmullRom, {}, {}, {}},
                                 {2, {1.05, 0.05, 0}, Interpolation::CatmullRom, {}, {}, {}},
                                 {3, {1.05, 4, 0}, Interpolation::CatmullRom, {}, {}, {}}};
  const PointCurve curve(keys, Extrapolation::Hold);
  double maxX = 0;
  for (int i = 0; i <= 3000; ++i) maxX = std::max(maxX, curve.at(i / 1000.0).x);
  EXPECT_LT(maxX, 1.12);
}

TEST(CameraPath, APauseBetweenTwoEqualKeysStaysPut) {
  std::vector<VectorKey> keys = flight();
  keys[2].value = keys[1].value;  // the camera waits from 1 s to 1.5 s
  const PointCurve curve(keys, Extrapolation::Hold);
  for (double t : {1.1, 1.25, 1.4}) EXPECT_EQ(curve.at(t), keys[1].value);
  for (int i = 0; i <= 500; ++i) ASSERT_TRUE(std::isfinite(glm::length(curve.at(i / 100.0)))) << i;
}

TEST(CameraPath, OtherInterpolationsAreComponentwise) {
  const PointCurve curve(flight(Interpolation::Linear), Extrapolation::Hold);
  EXPECT_NEAR(glm::length(curve.at(0.5) - glm::dvec3(-2, -1.75, 0.9)), 0, 1e-12);
}

TEST(CameraPath, ConstantSpeedVariesByLessThanOnePercentOverTheLength) {
  // Smooth paths (a polyline's corners would show in the chord lengths measured here).
  for (Interpolation interpolation : {Interpolation::CatmullRom, Interpolation::Bezier}) {
    const ConstantSpeedPath path(PointCurve(flight(interpolation), Extrapolation::Hold), Ease{}, Extrapolation::Hold);
    const int samples = 2000;
    const double dt = 5.0 / samples;
    double lo = 1e9, hi = 0, walked = 0;
    for (int i = 0; i < samples; ++i) {
      const double step = glm::length(path.at((i + 1) * dt) - path.at(i * dt));
      walked += step;
      lo = std::min(lo, step / dt), hi = std::max(hi, step / dt);
    }
    const double mean = path.length() / 5.0;
    EXPECT_LT((hi - lo) / mean, 0.01) << kInterpolationNames[static_cast<size_t>(interpolation)];
    EXPECT_NEAR(walked, path.length(), 1e-3 * path.length());
    // Same ends as the keys.
    EXPECT_NEAR(glm::length(path.at(0) - glm::dvec3(-3, -2, 1)), 0, 1e-9);
    EXPECT_NEAR(glm::length(path.at(5) - glm::dvec3(2, 2, 2)), 0, 1e-9);
  }
}

TEST(CameraPath, EasedPathCoversEasedDistances) {
  const PointCurve curve(flight(), Extrapolation::Hold);
  const ConstantSpeedPath steady(curve, Ease{}, Extrapolation::Hold);
  const ConstantSpeedPath eased(curve, Ease{EaseCurve::Quad, EaseDirection::In}, Extrapolation::Hold);
  // Half the time: a quarter of the way (u^2), which is where the steady path is at 1.25 s.
  EXPECT_NEAR(glm::length(eased.at(2.5) - steady.at(1.25)), 0, 1e-7);
}

}  // namespace
}  // namespace fracaleido::timeline
