#include "scene/camera_matrices.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace fracaleido::scene {
namespace {

// A camera with every part of the basis in play: off-axis, tilted up vector, roll, not square.
CameraState obliqueCamera() {
  CameraState camera;
  camera.position = {1.5f, -2.0f, 3.25f};
  camera.lookAt = {-0.25f, 0.5f, 0.125f};
  camera.up = {0.1f, 0.2f, 1.0f};
  camera.fovDegrees = 47;
  camera.rollDegrees = 23;
  return camera;
}

constexpr glm::ivec2 kSize{320, 180};

// The world point at `depth` along the view axis on the ray through image position (px, py).
glm::vec3 pointOnRay(const CameraBasis& basis, float px, float py, float depth) {
  const glm::vec3 ray = primaryRay(basis, kSize, px, py);
  return basis.position + ray * (depth / glm::dot(ray, basis.forward));
}

}  // namespace

TEST(CameraMatrices, WorldToNdcSendsEveryRayToItsImagePosition) {
  const CameraBasis basis = cameraBasis(obliqueCamera(), kSize);
  const glm::mat4 toNdc = exrWorldToNdc(basis);
  for (const glm::vec2 pixel : {glm::vec2{0, 0}, {160, 90}, {319.5f, 12.25f}, {33.5f, 179}, {320, 180}}) {
    for (const float depth : {0.5f, 3.0f, 40.0f}) {
      const glm::vec4 h = toNdc * glm::vec4(pointOnRay(basis, pixel.x, pixel.y, depth), 1);
      EXPECT_NEAR(h.x / h.w * kSize.x, pixel.x, 2e-3f) << depth;
      EXPECT_NEAR(h.y / h.w * kSize.y, pixel.y, 2e-3f) << depth;
      EXPECT_NEAR(h.z / h.w, 1.0f / depth, 1e-5f) << "the third coordinate keeps 1/depth";
    }
  }
}

TEST(CameraMatrices, ExrCameraSpaceIsRightUpAndDepth) {
  const CameraBasis basis = cameraBasis(obliqueCamera(), kSize);
  const glm::mat4 toCamera = exrWorldToCamera(basis);
  const glm::vec3 p = basis.position + 2.0f * basis.right - 0.5f * basis.up + 7.0f * basis.forward;
  const glm::vec4 c = toCamera * glm::vec4(p, 1);
  EXPECT_NEAR(c.x, 2.0f, 1e-5f);
  EXPECT_NEAR(c.y, -0.5f, 1e-5f);
  EXPECT_NEAR(c.z, 7.0f, 1e-5f);
  EXPECT_FLOAT_EQ(c.w, 1.0f);
  // Left-handed: the determinant of its rotation is -1.
  EXPECT_NEAR(glm::determinant(glm::mat3(toCamera)), -1.0f, 1e-5f);
}

TEST(CameraMatrices, CameraToWorldLooksDownMinusZWithYUp) {
  const CameraBasis basis = cameraBasis(obliqueCamera(), kSize);
  const glm::mat4 toWorld = cameraToWorld(basis);
  const glm::vec3 forward = toWorld * glm::vec4(0, 0, -1, 0);
  const glm::vec3 up = toWorld * glm::vec4(0, 1, 0, 0);
  const glm::vec3 origin = toWorld * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(glm::distance(forward, basis.forward), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(up, basis.up), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(origin, basis.position), 0.0f, 1e-6f);
  // A rotation (right-handed) and a translation: its inverse is the EXR camera with z negated.
  EXPECT_NEAR(glm::determinant(glm::mat3(toWorld)), 1.0f, 1e-5f);
  const glm::mat4 flipZ =
      glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 0, 0, 1));
  const glm::mat4 product = flipZ * exrWorldToCamera(basis) * toWorld;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0f : 0.0f, 1e-5f) << c << r;
}

}  // namespace fracaleido::scene
