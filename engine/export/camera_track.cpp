#include "export/camera_track.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

namespace fracaleido::exporting {

UpAxis upAxisOf(glm::vec3 up) {
  const glm::vec3 a = glm::abs(up);
  return (up.z > 0 && a.z >= a.x && a.z >= a.y) ? UpAxis::Z : UpAxis::Y;
}

glm::mat4 toYUp(UpAxis up) {
  if (up == UpAxis::Y) return glm::mat4(1.0f);
  return {glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 0, 1)};
}

namespace {

double nearestTurn(double angle, double previous) { return angle + 360.0 * std::round((previous - angle) / 360.0); }

}  // namespace

glm::vec3 eulerZxyDegrees(const glm::mat3& r, glm::vec3 previous) {
  // R = Ry(b) Rx(a) Rz(c): its third column is (cos a sin b, -sin a, cos a cos b) and its second
  // row (cos a sin c, cos a cos c, -sin a). m[column][row].
  const double sinA = -static_cast<double>(r[2][1]);
  const double a = std::asin(std::clamp(sinA, -1.0, 1.0));
  double b = 0, c = 0;
  if (std::abs(sinA) < 0.999999) {
    b = std::atan2(static_cast<double>(r[2][0]), static_cast<double>(r[2][2]));
    c = std::atan2(static_cast<double>(r[0][1]), static_cast<double>(r[1][1]));
  } else {
    // Looking straight along Y: only b - c (or b + c) is defined; keep Z's angle and solve Y's.
    c = glm::radians(static_cast<double>(previous.z));
    const double yz = std::atan2(-static_cast<double>(r[0][2]), static_cast<double>(r[0][0]));
    b = sinA > 0 ? yz + c : yz - c;
  }
  const double degrees = 180.0 / glm::pi<double>();
  return {static_cast<float>(nearestTurn(a * degrees, previous.x)),
          static_cast<float>(nearestTurn(b * degrees, previous.y)),
          static_cast<float>(nearestTurn(c * degrees, previous.z))};
}

}  // namespace fracaleido::exporting
