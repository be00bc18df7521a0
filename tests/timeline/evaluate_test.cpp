// Timeline -> FrameState: frames and times, the per-time checks, validate.
#include <cmath>
#include <functional>
#include <variant>

#include <gtest/gtest.h>

#include "error_capture.h"

#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

Timeline withOutput(const std::string& output) {
  return parseTimeline(
      "version: 1\noutput: " + output + "\nfractal: {operators: [box_fold: {}]}\ncamera: {position: [0, 0, 4]}\n",
      "t.yaml");
}

using testing::errorOf;

TEST(TimelineFrames, DurationTwoSecondsAt24FpsIs48Frames) {
  const Timeline t = withOutput("{fps: 24, duration: 2s}");
  EXPECT_EQ(frameCount(t), 48);
  EXPECT_DOUBLE_EQ(frameTime(t, 36), 1.5);
  EXPECT_EQ(evaluate(t, 1.5).frame, 36);
  EXPECT_EQ(evaluate(t, 1.5).timeSeconds, 1.5);
}

TEST(TimelineFrames, DurationWithoutUnitAndFractionalFps) {
  EXPECT_EQ(frameCount(withOutput("{fps: 24, duration: 2}")), 48);
  EXPECT_EQ(frameCount(withOutput("{fps: 29.97, duration: 10s}")), 300);  // 299.7 rounds to 300
  EXPECT_EQ(frameCount(withOutput("{fps: 24, frames: 7}")), 7);
  EXPECT_EQ(frameCount(withOutput("{resolution: [64, 64]}")), 240);  // defaults: 8 s at 30 fps
}

TEST(TimelineFrames, EveryFrameTimeEvaluatesToItsOwnFrame) {
  // 0.1 * 30 is 2.9999999999999996 in doubles: the frame must still be 3.
  const Timeline t = withOutput("{fps: 30, duration: 10s}");
  for (int f = 0; f < frameCount(t); ++f) ASSERT_EQ(evaluate(t, frameTime(t, f)).frame, f) << "frame " << f;
}

TEST(TimelineFrames, FrameIsClampedToTheTimeline) {
  const Timeline t = withOutput("{fps: 24, duration: 2s}");
  EXPECT_EQ(evaluate(t, 100.0).frame, 47);
  EXPECT_EQ(evaluate(t, 2.0).frame, 47);
  EXPECT_EQ(evaluate(t, -1.0).frame, 0);
  EXPECT_EQ(evaluate(t, std::nan("")).frame, 0);
  EXPECT_EQ(evaluate(t, 1.0 / 24 - 1e-6).frame, 0);  // just before frame 1 shows
}

TEST(TimelineEvaluate, OperatorsComeOutInOrderWithUnitDirections) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal:\n  operators:\n    - rotation: {axis: [0, 0, 2], angle: 90}\n"
      "    - plane_fold: {normal: [1e-30, 0, 0]}\n    - box_fold: {limit: 2}\n"
      "camera: {position: [0, 0, 4], up: [0, 3, 0]}\nlight: {direction: [0, 0, -3]}\n",
      "t.yaml");
  const scene::FrameState s = evaluate(t, 0);
  ASSERT_EQ(s.fractal.operators.size(), 3u);
  const fractal::Operator& rotation = s.fractal.operators[0];
  EXPECT_EQ(rotation.vector("axis"), glm::vec3(0, 0, 1));
  EXPECT_EQ(rotation.number("angle"), 90.0f);
  // A tiny non-zero normal is normalised without underflow.
  EXPECT_EQ(s.fractal.operators[1].vector("normal"), glm::vec3(1, 0, 0));
  EXPECT_EQ(s.fractal.operators[2].number("limit"), 2.0f);
  EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
  EXPECT_EQ(s.lights[0].direction, glm::vec3(0, 0, -1));
  // The fold's distance (its parameter 1) is not written: the shader takes it as a literal, and
  // the frame's operator says so too.
  const fractal::OperatorStack expected{&fractal::operatorNamed("rotation"),
                                        {&fractal::operatorNamed("plane_fold"), false, 1u << 1},
                                        &fractal::operatorNamed("box_fold")};
  EXPECT_EQ(operatorStack(t), expected);
  EXPECT_EQ(fractal::stackOf(s.fractal.operators), expected);
}

TEST(TimelineEvaluate, APlaneFoldsDistanceIsATrackAndTheRangeComesThrough) {
  const Timeline t = parseTimeline(
      "version: 1\noutput: {fps: 10, duration: 1s}\nfractal:\n  iterations: 6\n  operators:\n"
      "    - plane_fold: {normal: [0, 0, 1], distance: {keys: [{time: 0s, value: 0}, {time: 1s, value: 0.5}]}}\n"
      "    - rotation: {axis: [0, 1, 0], angle: 10, iterations: [1, 3]}\n"
      "camera:\n  position: [0, 0, 4]\n",
      "t.yaml");
  const scene::FrameState s = evaluate(t, 0.5);
  EXPECT_FLOAT_EQ(s.fractal.operators[0].number("distance"), 0.25f);
  EXPECT_EQ(s.fractal.operators[0].literalParams, 0u);  // a track: the shader reads it, even where it is 0
  EXPECT_FLOAT_EQ(evaluate(t, 0.0).fractal.operators[0].number("distance"), 0.0f);
  EXPECT_EQ(s.fractal.operators[1].iterations, (fractal::IterationRange{1, 3}));
  EXPECT_EQ(operatorStack(t), (fractal::OperatorStack{&fractal::operatorNamed("plane_fold"),
                                                      {&fractal::operatorNamed("rotation"), true}}));
}

TEST(TimelineEvaluate, CameraAtLookAtNamesCameraPosition) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal: {operators: [box_fold: {}]}\ncamera:\n  position: [1, 2, 3]\n  look_at: [1, 2, 3]\n",
      "t.yaml");
  const std::string expected =
      "t.yaml:4:13: error: camera.position: must differ from camera.look_at, both are [1, 2, 3]";
  EXPECT_EQ(errorOf([&] { evaluate(t, 0); }), expected);
  EXPECT_EQ(errorOf([&] { validateTimeline(t); }), expected);
}

TEST(TimelineEvaluate, UpParallelToTheViewNamesCameraUp) {
  const Timeline given = parseTimeline(
      "version: 1\nfractal: {operators: [box_fold: {}]}\ncamera:\n  position: [0, 0, 4]\n  up: [0, 0, -2]\n", "t.yaml");
  EXPECT_EQ(errorOf([&] { evaluate(given, 0); }),
            "t.yaml:5:7: error: camera.up: must not be parallel to the view direction [0, 0, -1] (from position to "
            "look_at), got [0, 0, -2]");
  // The default up: located at the camera map, and said to be the default.
  const Timeline defaulted =
      parseTimeline("version: 1\nfractal: {operators: [box_fold: {}]}\ncamera: {position: [0, -3, 0]}\n", "t.yaml");
  EXPECT_EQ(errorOf([&] { validateTimeline(defaulted); }),
            "t.yaml:3:9: error: camera.up: must not be parallel to the view direction [0, 1, 0] (from position to "
            "look_at), got [0, 1, 0] (the default)");
}

TEST(TimelineEvaluate, ValidateAcceptsAGoodTimeline) {
  EXPECT_EQ(errorOf([&] { validateTimeline(withOutput("{fps: 24, duration: 2s}")); }), "(no error)");
}

}  // namespace
}  // namespace fracaleido::timeline
