#include "scene/camera.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>

namespace fracaleido::scene {
namespace {

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

CameraState lookingDownMinusZ() {
  CameraState camera;
  camera.position = {0, 0, 4};
  camera.lookAt = {0, 0, 0};
  camera.up = {0, 1, 0};
  camera.fovDegrees = 90;
  return camera;
}

}  // namespace

TEST(Camera, BasisIsRightHandedWithUpOrthogonalised) {
  CameraState camera = lookingDownMinusZ();
  camera.up = {0, 1, 0.5f};  // not orthogonal to the view axis
  const CameraBasis b = cameraBasis(camera, {200, 100});
  expectNear(b.forward, {0, 0, -1});
  expectNear(b.right, {1, 0, 0});
  expectNear(b.up, {0, 1, 0});
  EXPECT_NEAR(b.tanHalfFov, 1.0f, 1e-6f);
  EXPECT_FLOAT_EQ(b.aspect, 2.0f);
}

TEST(Camera, PixelCentresFollowTheDocumentedFormula) {
  const glm::ivec2 size{200, 100};
  const CameraBasis b = cameraBasis(lookingDownMinusZ(), size);
  // Centre of the image: straight ahead.
  expectNear(primaryRay(b, size, 100, 50), {0, 0, -1});
  // Top-left pixel centre: sx = 0.5/200*2-1, sy = 1-0.5/100*2, x scaled by aspect 2.
  const float sx = (0.5f / 200.0f * 2.0f - 1.0f) * 2.0f, sy = 1.0f - 0.5f / 100.0f * 2.0f;
  expectNear(primaryRay(b, size, 0.5f, 0.5f), glm::normalize(glm::vec3(sx, sy, -1)));
}

TEST(Camera, RollTurnsTheCameraCounterClockwise) {
  CameraState camera = lookingDownMinusZ();
  camera.rollDegrees = 90;
  const CameraBasis b = cameraBasis(camera, {100, 100});
  // The camera's right vector turns towards its old up.
  expectNear(b.right, {0, 1, 0});
  expectNear(b.up, {-1, 0, 0});
}

TEST(Camera, ConeFactorIsPixelAngleOverDetail) {
  const CameraBasis b = cameraBasis(lookingDownMinusZ(), {640, 360});
  EXPECT_NEAR(pixelAngle(b, 360), 2.0f / 360.0f, 1e-7f);
  EXPECT_NEAR(coneFactor(b, 360, 2.0f), 1.0f / 360.0f, 1e-7f);
}

// Through a point of the lens, every ray still meets the pinhole's at the focus plane, and a
// point at depth z moves on the film by offset (1/focus - 1/z), the thin lens's rule.
TEST(Camera, ThroughALensPointRaysMeetThePinholesAtTheFocusPlane) {
  CameraState camera = lookingDownMinusZ();
  camera.aperture = 0.2f;
  camera.focusDistance = 3;
  const glm::ivec2 size{200, 100};
  const CameraBasis pinhole = cameraBasis(camera, size);
  const glm::vec2 disk{0.6f, -0.5f};
  const CameraBasis lens = throughLens(pinhole, camera, disk);
  const glm::vec3 offset = 0.2f * (0.6f * pinhole.right - 0.5f * pinhole.up);
  expectNear(lens.position, pinhole.position + offset);
  for (const glm::vec2 film : {glm::vec2(10.5f, 20.5f), glm::vec2(150.5f, 80.5f)}) {
    const glm::vec3 a = primaryRay(pinhole, size, film.x, film.y), b = primaryRay(lens, size, film.x, film.y);
    // Where each ray reaches camera-space depth 3.
    const glm::vec3 atFocusA = pinhole.position + a * (3.0f / glm::dot(a, pinhole.forward));
    const glm::vec3 atFocusB = lens.position + b * (3.0f / glm::dot(b, lens.forward));
    expectNear(atFocusB, atFocusA);
  }
  // A point at depth 6 straight ahead: on the film (tan units) at offset (1/3 - 1/6) from the centre.
  const glm::vec3 point = pinhole.position + 6.0f * pinhole.forward;
  const glm::vec3 toPoint = point - lens.position;
  const float depth = glm::dot(toPoint, lens.forward);
  const glm::vec3 film = toPoint / depth - lens.forward - lens.shear;  // in the pinhole's view-ray units
  EXPECT_NEAR(glm::dot(film, pinhole.right), 0.2f * 0.6f * (1 / 3.0f - 1 / 6.0f), 1e-6f);
  EXPECT_NEAR(glm::dot(film, pinhole.up), -0.2f * 0.5f * (1 / 3.0f - 1 / 6.0f), 1e-6f);
}

// The lens's centre, or a lens of radius 0, is the pinhole, bit for bit.
TEST(Camera, ThePinholeIsTheLensOfRadiusZero) {
  CameraState camera = lookingDownMinusZ();
  camera.focusDistance = 2;
  const glm::ivec2 size{64, 36};
  const CameraBasis pinhole = cameraBasis(camera, size);
  for (const auto& [aperture, disk] : {std::pair{0.0f, glm::vec2(0.7f, 0.1f)}, std::pair{0.3f, glm::vec2(0.0f)}}) {
    camera.aperture = aperture;
    const CameraBasis lens = throughLens(pinhole, camera, disk);
    EXPECT_EQ(lens.position, pinhole.position);
    for (int y = 0; y < size.y; y += 7)
      for (int x = 0; x < size.x; x += 5)
        EXPECT_EQ(primaryRay(lens, size, float(x) + 0.5f, float(y) + 0.5f),
                  primaryRay(pinhole, size, float(x) + 0.5f, float(y) + 0.5f));
  }
}

}  // namespace fracaleido::scene
