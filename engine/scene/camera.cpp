#include "scene/camera.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace fracaleido::scene {

CameraBasis cameraBasis(const CameraState& camera, glm::ivec2 resolution) {
  CameraBasis b;
  b.position = camera.position;
  b.forward = glm::normalize(camera.lookAt - camera.position);
  glm::vec3 right = glm::normalize(glm::cross(b.forward, camera.up));
  glm::vec3 up = glm::cross(right, b.forward);
  // Roll: counter-clockwise as seen by the camera, i.e. the image content turns clockwise.
  const float roll = camera.rollDegrees * glm::pi<float>() / 180.0f;
  const float c = std::cos(roll), s = std::sin(roll);
  b.right = c * right + s * up;
  b.up = c * up - s * right;
  b.tanHalfFov = std::tan(0.5f * camera.fovDegrees * glm::pi<float>() / 180.0f);
  b.aspect = static_cast<float>(resolution.x) / static_cast<float>(resolution.y);
  return b;
}

glm::vec3 primaryRay(const CameraBasis& b, glm::ivec2 resolution, float px, float py) {
  const float sx = px / static_cast<float>(resolution.x) * 2.0f - 1.0f;
  const float sy = 1.0f - py / static_cast<float>(resolution.y) * 2.0f;
  return glm::normalize(b.forward + sx * b.tanHalfFov * b.aspect * b.right + sy * b.tanHalfFov * b.up + b.shear);
}

CameraBasis throughLens(CameraBasis basis, const CameraState& camera, glm::vec2 diskPoint) {
  const glm::vec3 offset = camera.aperture * (diskPoint.x * basis.right + diskPoint.y * basis.up);
  basis.position += offset;
  basis.shear = -offset / camera.focusDistance;
  return basis;
}

float pixelAngle(const CameraBasis& b, int height) { return 2.0f * b.tanHalfFov / static_cast<float>(height); }

float coneFactor(const CameraBasis& b, int height, float detail) { return pixelAngle(b, height) / detail; }

}  // namespace fracaleido::scene
