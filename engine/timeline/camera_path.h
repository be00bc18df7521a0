#pragma once
// Camera paths: points in space over time. Pure maths, no YAML.
//
// PointCurve is a vector curve (interpolation.h) whose catmull_rom segments are centripetal
// Catmull-Rom (Yuksel, Schaefer & Keyser, CAD 43 (2011) 747-755): knots s_{i+1} = s_i +
// |P_{i+1} - P_i|^0.5, the one parametrisation of the family that never forms cusps or
// self-intersections inside a segment. The curve in s is cubic Hermite with the Barry-Goldman
// tangents m_i = (P_i - P_{i-1})/(s_i - s_{i-1}) - (P_{i+1} - P_{i-1})/(s_{i+1} - s_{i-1})
// + (P_{i+1} - P_i)/(s_{i+1} - s_i), so it is C1 in s. Time drives s through a monotone cubic
// s(t) through (t_i, s_i) (Fritsch-Carlson), so the camera reaches key i at t_i, never backs
// up, and its velocity dP/dt = P'(s) s'(t) is continuous at keys. With `hold` s'(t) is 0 at
// the end keys: the camera starts from rest and comes to rest, C1 into the held position.
//
// ConstantSpeedPath re-times such a curve by arc length (camera.path: {speed: constant}):
// between the first and last key the camera covers equal distances in equal times (or eased
// distances), so inner key times only shape the path.
#include <vector>

#include <glm/vec3.hpp>

#include "timeline/interpolation.h"

namespace fracaleido::timeline {

class PointCurve {
 public:
  // At least one key, times strictly increasing.
  PointCurve(std::vector<VectorKey> keys, Extrapolation extrapolation);

  glm::dvec3 at(double timeSeconds) const;

  double firstTime() const { return times_.front(); }
  double lastTime() const { return times_.back(); }

 private:
  glm::dvec3 centripetal(size_t i, double u) const;

  std::vector<VectorKey> keys_;
  Extrapolation extrapolation_;
  VectorCurve components_;  // every segment that is not catmull_rom, and extrapolation
  std::vector<double> times_;
  std::vector<double> knots_;             // s_i
  std::vector<glm::dvec3> knotTangents_;  // dP/ds at each key
  std::vector<double> knotRates_;         // ds/dt at each key
};

class ConstantSpeedPath {
 public:
  // `ease` warps the fraction of the path covered over [first key, last key]; outside that
  // range the extrapolation holds, loops, or continues along the end direction at the speed.
  ConstantSpeedPath(PointCurve curve, Ease ease, Extrapolation extrapolation);

  glm::dvec3 at(double timeSeconds) const;
  double length() const { return cumulative_.back(); }

 private:
  double speed(double t) const;                        // |dP/dt| of the underlying curve
  double lengthBetween(double from, double to) const;  // by Gauss-Legendre quadrature
  double timeAtLength(double length) const;

  PointCurve curve_;
  Ease ease_;
  Extrapolation extrapolation_;
  std::vector<double> pieceTimes_;  // the curve's time range cut into short pieces
  std::vector<double> cumulative_;  // arc length at each piece boundary
};

}  // namespace fracaleido::timeline
