// Keyframe tracks read from YAML: every kind of value, defaults, frame times, the camera path,
// and values checked at every time.
#include <cmath>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include "error_capture.h"

#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

const std::string kFractal = "version: 1\nfractal:\n  operators:\n    - box_fold: {}\n";
const std::string kCamera = "camera: {position: [0, 0, 4]}\n";

Timeline parse(const std::string& yaml) { return parseTimeline(yaml, "t.yaml"); }

using testing::errorOf;

TEST(Tracks, PlainValuesAreNotAnimated) {
  const Timeline t = parse(kFractal + kCamera);
  EXPECT_FALSE(t.camera.fovDegrees.animated());
  EXPECT_FALSE(t.camera.position.animated());
}

TEST(Tracks, NumberTrackDefaultsToLinearAndHoldsOutsideItsKeys) {
  const Timeline t = parse(kFractal + kCamera +
                           "light:\n  intensity:\n    keys:\n      - {time: 1s, value: 2}\n"
                           "      - {time: 3, value: 4}\n");
  const Param<float>& p = t.lights[0].intensity;
  ASSERT_TRUE(p.animated());
  EXPECT_EQ(p.value, 2.0f) << "value holds the first key";
  EXPECT_EQ(p.loc.line, 8) << "where the track's map starts";
  EXPECT_EQ(p.at(0), 2.0f);
  EXPECT_EQ(p.at(2), 3.0f);
  EXPECT_EQ(p.at(10), 4.0f);
  EXPECT_EQ(evaluate(t, 2.5).lights[0].intensity, 3.5f);
}

TEST(Tracks, FrameKeysUseTheFrameRateEvenWhenOutputComesLater) {
  const Timeline t = parse(kFractal + kCamera +
                           "light:\n  intensity: {keys: [{frame: 0, value: 0}, {frame: 48, value: 1}]}\n"
                           "output: {fps: 24, frames: 49}\n");
  EXPECT_EQ(t.lights[0].intensity.track->keys()[1].timeSeconds, 2.0);
  EXPECT_EQ(t.lights[0].intensity.at(1.0), 0.5f);
}

TEST(Tracks, FovIsInterpolatedInLogTanHalfAngle) {
  const Timeline t = parse(kFractal +
                           "camera:\n  position: [0, 0, 4]\n  fov: {keys: [{time: 0, value: 60}, "
                           "{time: 2, value: 20}]}\n");
  const double pi = std::numbers::pi;
  const double expected = 2 * std::atan(std::sqrt(std::tan(30 * pi / 180) * std::tan(10 * pi / 180))) * 180 / pi;
  EXPECT_NEAR(t.camera.fovDegrees.at(1), expected, 1e-4);
  EXPECT_LT(t.camera.fovDegrees.at(1), 40.0f) << "not the plain average of the degrees";
}

TEST(Tracks, LogSpaceMakesEqualStepsEqualFactors) {
  const Timeline t = parse(
      "version: 1\nfractal:\n  scale: {space: log, keys: [{time: 0, value: 1}, {time: 2, value: 4}]}\n"
      "  operators: [box_fold: {}]\n" +
      kCamera);
  EXPECT_NEAR(t.fractal.scale.at(1), 2.0f, 1e-6);
  EXPECT_NEAR(t.fractal.scale.at(0.5), std::sqrt(2.0f), 1e-6);
}

TEST(Tracks, IntegersAreRoundedToTheNearestInteger) {
  const Timeline t = parse(
      "version: 1\nfractal:\n  iterations: {keys: [{time: 0, value: 10}, {time: 1, value: 13}]}\n"
      "  operators: [box_fold: {}]\n" +
      kCamera);
  EXPECT_EQ(t.fractal.iterations.at(0.49), 11);  // 11.47
  EXPECT_EQ(t.fractal.iterations.at(0.5), 12);   // 11.5 rounds away from zero
  EXPECT_EQ(evaluate(t, 1).fractal.iterations, 13);
}

TEST(Tracks, DirectionsTurnOnTheSphere) {
  const Timeline t = parse(kFractal + kCamera +
                           "light:\n  direction:\n    keys:\n      - {time: 0, value: [2, 0, 0]}\n"
                           "      - {time: 1, value: [0, 0.5, 0]}\n");
  const glm::vec3 mid = evaluate(t, 0.5).lights[0].direction;
  EXPECT_NEAR(mid.x, std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(mid.y, std::sqrt(0.5f), 1e-6);
  EXPECT_EQ(t.lights[0].direction.track->keys()[0].value, glm::dvec3(1, 0, 0)) << "keys are normalised on load";
}

TEST(Tracks, OperatorParametersAreTracksToo) {
  const Timeline t = parse(
      "version: 1\nfractal:\n  operators:\n"
      "    - plane_fold: {normal: {interpolation: smooth, keys: [{time: 0, value: [1, 0, 0]}, {time: 2, value: [0, 0, "
      "1]}]}}\n"
      "    - rotation: {axis: [0, 0, 1], angle: {keys: [{time: 0, value: 0}, {time: 1, value: 360}]}}\n"
      "    - sphere_fold: {min_radius2: {keys: [{time: 0, value: 0.1}, {time: 1, value: 0.5}]}, fixed_radius2: 1}\n" +
      kCamera);
  const scene::FrameState s = evaluate(t, 0.5);
  const glm::vec3 normal = s.fractal.operators[0].vector("normal");
  EXPECT_NEAR(glm::length(normal), 1.0f, 1e-6);
  EXPECT_NEAR(normal.x, std::cos(0.15625f * std::numbers::pi_v<float> / 2), 1e-6)
      << "smoothstep(0.25) of a quarter turn";
  EXPECT_EQ(s.fractal.operators[1].number("angle"), 180.0f) << "angles as written";
  EXPECT_NEAR(s.fractal.operators[2].number("min_radius2"), 0.3f, 1e-6);
}

TEST(Tracks, PerKeyInterpolationAndEaseOverrideTheTrackDefault) {
  const Timeline t = parse(kFractal +
                           "camera:\n  position: [0, 0, 4]\n  roll:\n    interpolation: step\n"
                           "    ease: in_quad\n    keys:\n      - {time: 0, value: 0}\n"
                           "      - {time: 1, value: 10, interpolation: linear}\n"
                           "      - {time: 2, value: 20, ease: none}\n      - {time: 3, value: 30}\n");
  const Param<float>& roll = t.camera.rollDegrees;
  EXPECT_EQ(roll.at(0.5), 0.0f) << "the track's step";
  EXPECT_EQ(roll.at(1.5), 12.5f) << "linear with the track's in_quad: 10 + 10 * 0.25";
  EXPECT_EQ(roll.at(2.5), 20.0f) << "step again; the ease changes nothing";
}

TEST(Tracks, CameraPositionDefaultsToCatmullRomThroughItsKeys) {
  const Timeline t = parse(kFractal +
                           "camera:\n  position:\n    keys:\n      - {time: 0, value: [0, 0, 4]}\n"
                           "      - {time: 1, value: [1, 0, 3]}\n      - {time: 3, value: [0, 2, 2]}\n");
  ASSERT_EQ(t.camera.position.track->keys()[0].interpolation, Interpolation::CatmullRom);
  EXPECT_EQ(evaluate(t, 1).camera.position, glm::vec3(1, 0, 3));
  EXPECT_EQ(evaluate(t, 3).camera.position, glm::vec3(0, 2, 2));
}

TEST(Tracks, ConstantSpeedPathMovesEqualDistancesInEqualTimes) {
  const Timeline t = parse(kFractal +
                           "output: {fps: 10, frames: 31}\ncamera:\n  path: {speed: constant}\n"
                           "  position:\n    keys:\n      - {time: 0, value: [0, 0, 4]}\n"
                           "      - {time: 0.5, value: [1, 0, 3]}\n      - {time: 3, value: [0, 2, 2]}\n");
  double lo = 1e9, hi = 0;
  for (int f = 0; f < 30; ++f) {
    const double step =
        glm::length(evaluate(t, (f + 1) / 10.0).camera.position - evaluate(t, f / 10.0).camera.position);
    lo = std::min(lo, step), hi = std::max(hi, step);
  }
  EXPECT_LT((hi - lo) / hi, 0.01);
}

TEST(Tracks, ColoursAreInterpolatedAsWrittenThenDecoded) {
  const Timeline t =
      parse(kFractal + kCamera + "background: {keys: [{time: 0, value: [0, 0, 0]}, {time: 1, value: [1, 1, 1]}]}\n");
  EXPECT_EQ(t.background.at(0.5), glm::vec3(0.5f));
  EXPECT_NEAR(evaluate(t, 0.5).background.x, 0.21404f, 1e-5) << "sRGB 0.5 decoded";
}

TEST(Tracks, OneKeyIsAConstantAndAMixOfTimesAndFramesIsFine) {
  const Timeline one = parse(kFractal + kCamera + "shading: {ambient: {keys: [{time: 2s, value: 0.5}]}}\n");
  EXPECT_EQ(one.shading.ambient.at(0), 0.5f);
  const Timeline mixed = parse(kFractal + kCamera + "output: {fps: 10}\n" +
                               "shading: {ambient: {keys: [{time: 0.5s, value: 0}, {frame: 10, value: 1}]}}\n");
  EXPECT_EQ(mixed.shading.ambient.at(0.75), 0.5f);
}

TEST(Tracks, OvershootOutsideTheRuleIsAnErrorAtThatTime) {
  // catmull_rom dips below 0 between the first two keys (m1 = 2.5: at 0.1 s it is
  // (0.1^3 - 0.1^2) * 2.5 = -0.0225): intensity must be at least 0.
  const Timeline t = parse(kFractal + kCamera +
                           "output: {fps: 10, frames: 40}\nlight:\n  intensity:\n    interpolation: catmull_rom\n"
                           "    keys:\n      - {time: 0, value: 0}\n      - {time: 1, value: 0}\n"
                           "      - {time: 2, value: 5}\n      - {time: 3, value: 5}\n");
  EXPECT_EQ(errorOf([&] { validateTimeline(t); }),
            "t.yaml:11:9: error: light.intensity: must be at least 0, got -0.0225 at 0.1 s, between keys[0] at 0 s and "
            "keys[1] at 1 s, where the curve overshoots its keys (linear and monotone never do)");
}

// A linear segment leaves its keys' range only through its ease: the message blames the ease,
// and prints the frame's time to the millisecond (frame 1 at 30 fps), not 0.03333333333333333.
TEST(Tracks, AnEaseThatOvershootsIsBlamedForLeavingTheRule) {
  const Timeline t = parse(kFractal + kCamera +
                           "output: {fps: 30, frames: 40}\nlight:\n  intensity:\n"
                           "    keys:\n      - {time: 0, value: 0, ease: in_back}\n      - {time: 1, value: 1}\n");
  EXPECT_EQ(errorOf([&] { validateTimeline(t); }),
            "t.yaml:10:9: error: light.intensity: must be at least 0, got -0.0017905859 at 0.033 s, between keys[0] at "
            "0 s and keys[1] at 1 s, where keys[0]'s ease in_back overshoots (back and elastic eases do; the other "
            "eases never leave the keys' range)");
}

TEST(Tracks, LinearExtrapolationLeavingTheRuleIsAnError) {
  const Timeline t = parse(kFractal + kCamera +
                           "output: {fps: 1, frames: 5}\nlight:\n  intensity:\n    extrapolate: linear\n"
                           "    keys: [{time: 0, value: 2}, {time: 1, value: 1}]\n");
  EXPECT_EQ(
      errorOf([&] { validateTimeline(t); }),
      "t.yaml:10:33: error: light.intensity: must be at least 0, got -1 at 3 s, after the last key (extrapolated)");
}

// With a shutter, the samples' times are validated too: frame 0's earlier samples fall before
// the first key, where the linear extrapolation is below 0 (at frame 0 itself it is 0).
TEST(Tracks, ValuesAtTheSamplesTimesAreValidatedWithAShutter) {
  const std::string track =
      "light:\n  intensity:\n    extrapolate: linear\n"
      "    keys: [{time: 0, value: 0}, {time: 1, value: 1}]\n";
  EXPECT_NO_THROW(validateTimeline(parse(kFractal + kCamera + "output: {fps: 10, frames: 5}\n" + track)));
  const Timeline shutter =
      parse(kFractal + kCamera + "output: {fps: 10, frames: 5}\nrender: {samples: 2, shutter: 0.5}\n" + track);
  // Sample 0 of 2 at 0 + 0.5 x (1/4 - 1/2) / 10 s.
  EXPECT_EQ(errorOf([&] { validateTimeline(shutter); }),
            "t.yaml:11:12: error: light.intensity: must be at least 0, got -0.0125 at -0.013 s, before the first key "
            "(extrapolated)");
}

TEST(Tracks, CrossingSphereFoldRadiiAreAnErrorAtThatTime) {
  const Timeline t = parse(
      "version: 1\noutput: {fps: 2, frames: 5}\nfractal:\n  operators:\n"
      "    - sphere_fold: {min_radius2: {keys: [{time: 0, value: 0.5}, {time: 2, value: 1.5}]}}\n" +
      kCamera);
  EXPECT_EQ(
      errorOf([&] { validateTimeline(t); }),
      "t.yaml:5:34: error: fractal.operators[0].sphere_fold.min_radius2: must be at most fixed_radius2 (1), got 1.25 "
      "at 1.5 s");
}

TEST(Tracks, CameraAtLookAtAtOneTimeSaysWhen) {
  const Timeline t = parse(kFractal +
                           "output: {fps: 4, frames: 9}\ncamera:\n  position: {keys: [{time: 0, value: [0, 0, "
                           "-1]}, {time: 2, value: [0, 0, 1]}], interpolation: linear}\n");
  EXPECT_EQ(errorOf([&] { validateTimeline(t); }),
            "t.yaml:7:13: error: camera.position: must differ from camera.look_at, both are [0, 0, 0] at 1 s");
}

// A one-key camera path (catmull_rom by default) holds its key; building its tangents once
// read outside the key list (found by the fuzzer under UBSan).
TEST(Track, SingleKeyCameraPathHoldsItsKey) {
  for (const char* path : {"", "  path: {speed: keys}\n"}) {
    const Timeline t = parse(kFractal + "camera:\n" + path + "  position: {keys: [{time: 1s, value: [0, 1, 4]}]}\n");
    EXPECT_EQ(evaluate(t, 0).camera.position, glm::vec3(0, 1, 4));
    EXPECT_EQ(evaluate(t, 5).camera.position, glm::vec3(0, 1, 4));
  }
}

}  // namespace
}  // namespace fracaleido::timeline
