#include "scene/camera.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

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

}  // namespace fracaleido::scene
