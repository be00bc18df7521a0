#pragma once
// Keyframe curves of unit directions (light.direction, plane-fold normals, rotation axes):
// interpolated on the unit sphere so every value is a direction, whatever the interpolation's
// name. Pure maths, no YAML.
//   step                  holds the key's direction
//   linear                slerp: the great-circle arc at constant angular speed
//   smooth                slerp with smoothstep in u (at rest at both keys)
//   catmull_rom           a spherical cubic: a Bezier curve on the sphere built by de
//                         Casteljau's construction with slerp (Shoemake 1985), its control
//                         points one third of a segment along time-aware tangents
//                         w_i = (log_i(p_{i+1}) - log_i(p_{i-1})) / (t_{i+1} - t_{i-1}),
//                         so it is C1 in time at inner keys
//   monotone              the same, with each tangent limited to 3 times the slower
//                         neighbouring segment's angular speed (Fritsch-Carlson's bound) and
//                         zero where the path turns back by more than 90 degrees
// End tangents follow the extrapolation as for numbers (interpolation.h). Consecutive keys
// must not be opposite (the arc between them would have no direction): the reader checks.
#include <vector>

#include <glm/vec3.hpp>

#include "timeline/interpolation.h"

namespace fracaleido::timeline {

struct DirectionKey {
  double time = 0;                                      // seconds
  glm::dvec3 direction;                                 // unit
  Interpolation interpolation = Interpolation::Linear;  // bezier reads as catmull_rom
  Ease ease;
};

// The angle between unit vectors a and b, radians, accurate for tiny and near-opposite angles.
double angleBetween(const glm::dvec3& a, const glm::dvec3& b);

// Constant-speed interpolation on the great circle from unit a to unit b; u in [0, 1].
glm::dvec3 slerp(const glm::dvec3& a, const glm::dvec3& b, double u);

// The sphere's logarithm and exponential at unit `base`: log gives the tangent vector at base
// pointing along the arc to `target`, as long as the arc (radians); exp walks such a vector.
glm::dvec3 sphereLog(const glm::dvec3& base, const glm::dvec3& target);
glm::dvec3 sphereExp(const glm::dvec3& base, const glm::dvec3& tangent);

class DirectionCurve {
 public:
  // At least one key, times strictly increasing, directions unit, no two consecutive opposite.
  DirectionCurve(std::vector<DirectionKey> keys, Extrapolation extrapolation);

  glm::dvec3 at(double timeSeconds) const;  // unit

 private:
  glm::dvec3 segment(size_t i, double u) const;

  std::vector<DirectionKey> keys_;
  Extrapolation extrapolation_;
  std::vector<double> times_;
  std::vector<glm::dvec3> catmullRom_;  // tangent at each key, radians per second
  std::vector<glm::dvec3> monotone_;
};

}  // namespace fracaleido::timeline
