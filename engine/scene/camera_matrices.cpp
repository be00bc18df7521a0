#include "scene/camera_matrices.h"

#include <glm/geometric.hpp>

namespace fracaleido::scene {

glm::mat4 cameraToWorld(const CameraBasis& b) {
  return {glm::vec4(b.right, 0), glm::vec4(b.up, 0), glm::vec4(-b.forward, 0), glm::vec4(b.position, 1)};
}

glm::mat4 exrWorldToCamera(const CameraBasis& b) {
  glm::mat4 m(1.0f);  // m[column][row]: the rows are the axes, translated to the camera
  const glm::vec3 axes[3] = {b.right, b.up, b.forward};
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) m[column][row] = axes[row][column];
    m[3][row] = -glm::dot(axes[row], b.position);
  }
  return m;
}

glm::mat4 exrWorldToNdc(const CameraBasis& b) {
  // A camera-space point (x, y, z) is on the image at x / (z tan(fov/2) aspect) and
  // y / (z tan(fov/2)) from the centre in half-widths and half-heights (camera.h): to NDC,
  // u = 1/2 + x / (2 z tan aspect), v = 1/2 - y / (2 z tan), as (X, Y, 1, z) / z.
  glm::mat4 projection(0.0f);
  projection[0][0] = 0.5f / (b.tanHalfFov * b.aspect);
  projection[2][0] = 0.5f;
  projection[1][1] = -0.5f / b.tanHalfFov;
  projection[2][1] = 0.5f;
  projection[3][2] = 1.0f;
  projection[2][3] = 1.0f;
  return projection * exrWorldToCamera(b);
}

}  // namespace fracaleido::scene
