// Path safety: the distance estimator along the camera path, between frames too.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

// The seed's Devils Hedron at 12 iterations, 320x180 at 10 fps; lines 1-9. Along the z axis
// its surface is at z = +-1 and z = +-0.25 (the camera crosses walls there).
const std::string kHedron =
    "version: 1\noutput: {resolution: [320, 180], fps: 10, frames: 21}\nfractal:\n  iterations: 12\n  operators:\n"
    "    - plane_fold: {normal: [0.71, 0.71, 0]}\n    - plane_fold: {normal: [0.71, 0, 0.71]}\n"
    "    - plane_fold: {normal: [0, 0.71, 0.71]}\n    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1}\n";

std::vector<std::string> warningsOf(const std::string& camera) {
  std::vector<std::string> texts;
  for (const Warning& w : cameraPathWarnings(parseTimeline(kHedron + camera, "t.yaml"))) texts.push_back(w.text());
  return texts;
}

TEST(PathSafety, ACameraFarFromTheFractalIsFine) { EXPECT_TRUE(warningsOf("camera: {position: [0, 0, 4]}\n").empty()); }

TEST(PathSafety, CrossingWallsBetweenFramesIsFoundWithTheNearestKey) {
  // Straight down the z axis at 4 units per second, looking 1 unit ahead: no frame lands on a
  // wall (frames are at z = 4 - 0.4 f), yet the camera goes through four of them.
  const std::vector<std::string> warnings = warningsOf(
      "camera:\n  look_at: {interpolation: linear, keys: [{time: 0, value: [0, 0, 3]}, {time: 2, value: [0, 0, -5]}]}\n"
      "  position:\n    interpolation: linear\n    keys:\n      - {time: 0, value: [0, 0, 4]}\n"
      "      - {time: 2, value: [0, 0, -4]}\n");
  ASSERT_EQ(warnings.size(), 4u);
  EXPECT_EQ(warnings[0],
            "t.yaml:15:9: warning: camera.position: the camera enters the fractal from 0.738 s to 0.763 s (frame 7), "
            "closest at 0.75 s: 0.000211 from the surface, less than one pixel's cone width at the look_at distance "
            "(0.00642); the nearest position key is keys[0] at 0 s");
  EXPECT_EQ(warnings[3],
            "t.yaml:16:9: warning: camera.position: the camera enters the fractal from 1.238 s to 1.263 s (frame 12), "
            "closest at 1.25 s: 0.000211 from the surface, less than one pixel's cone width at the look_at distance "
            "(0.00642); the nearest position key is keys[1] at 2 s");
}

TEST(PathSafety, ComingCloseIsAWarningOfItsOwn) {
  // Just outside the wall at z = 1, looking away from it.
  EXPECT_EQ(warningsOf("camera: {position: [0, 0, 1.04], look_at: [0, 0, 2.04]}\n"),
            std::vector<std::string>{
                "t.yaml:10:20: warning: camera.position: the camera comes within 3.1 pixels' cone width of the fractal "
                "from 0 s to 2 s (frames 0-20), closest at 0 s: 0.0201 from the surface, where 4 pixels' cone width at "
                "the look_at distance is 0.0257"});
}

TEST(PathSafety, AStaticCameraInsideIsOneWarningForTheWholeShot) {
  EXPECT_EQ(warningsOf("camera: {position: [0, 0, 1.001], look_at: [0, 0, -2]}\n"),
            std::vector<std::string>{
                "t.yaml:10:20: warning: camera.position: the camera enters the fractal from 0 s to 2 s (frames 0-20), "
                "closest at 0 s: 0.000646 from the surface, less than one pixel's cone width at the look_at distance "
                "(0.0193)"});
}

}  // namespace
}  // namespace fracaleido::timeline
