#include "export/camera_track.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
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

glm::dvec3 nearestTurns(glm::dvec3 angles, glm::vec3 previous) {
  return {nearestTurn(angles.x, previous.x), nearestTurn(angles.y, previous.y), nearestTurn(angles.z, previous.z)};
}

}  // namespace

glm::vec3 eulerZxyDegrees(const glm::mat3& r, glm::vec3 previous) {
  // R = Ry(b) Rx(a) Rz(c): its third column is (cos a sin b, -sin a, cos a cos b) and its second
  // row (cos a sin c, cos a cos c, -sin a). m[column][row].
  const double sinA = -static_cast<double>(r[2][1]);
  const double cosA = std::hypot(static_cast<double>(r[0][1]), static_cast<double>(r[1][1]));
  const double degrees = 180.0 / glm::pi<double>();
  glm::dvec3 angles;
  angles.x = std::atan2(sinA, cosA) * degrees;
  if (cosA > 1e-6) {
    angles.y = std::atan2(static_cast<double>(r[2][0]), static_cast<double>(r[2][2])) * degrees;
    angles.z = std::atan2(static_cast<double>(r[0][1]), static_cast<double>(r[1][1])) * degrees;
  } else {
    // Looking straight along Y: only b - c (or b + c) is defined; keep Z's angle and solve Y's.
    angles.z = static_cast<double>(previous.z);
    const double yz = std::atan2(-static_cast<double>(r[0][2]), static_cast<double>(r[0][0])) * degrees;
    angles.y = sinA > 0 ? yz + angles.z : yz - angles.z;
  }
  // The same rotation is also (180 - a, b + 180, c + 180): past a pitch of 90 degrees that one
  // continues the previous frame's angles, where the first would turn Y and Z half round.
  const glm::dvec3 first = nearestTurns(angles, previous);
  const glm::dvec3 second = nearestTurns({180.0 - angles.x, angles.y + 180.0, angles.z + 180.0}, previous);
  const glm::dvec3 before(previous);
  const auto distance = [&](const glm::dvec3& a) {
    const glm::dvec3 d = glm::abs(a - before);
    return d.x + d.y + d.z;
  };
  return glm::vec3(distance(second) < distance(first) ? second : first);
}

}  // namespace fracaleido::exporting
