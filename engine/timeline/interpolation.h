#pragma once
// Keyframe curves of one number: the interpolations of docs/timeline-format.md,
// pure maths, no YAML. Vectors are three of these (engine/timeline/track.cpp); directions
// and camera paths have their own curves (spherical.h, camera_path.h) built from the same
// pieces.
//
// Blender's convention: a key's interpolation and ease shape the segment from that key to the
// next; the last key's have no effect. On a segment from key i to key i+1 (duration h), time t
// becomes u = (t - t_i) / h, the ease warps u, and the interpolation is applied at the warped u.
//   step         holds key i's value until key i+1
//   linear       lerp
//   smooth       cubic Hermite with zero tangents (smoothstep in u)
//   catmull_rom  cubic Hermite with time-aware finite-difference tangents
//                m_i = (v_{i+1} - v_{i-1}) / (t_{i+1} - t_{i-1}): C1 in time at inner keys
//   monotone     Fritsch-Carlson (1980): piecewise cubic Hermite that never leaves the range
//                of the two keys it joins (tangent 0 at a key that is a local extremum)
//   bezier       a cubic Bezier in (time, value) with per-key handles, kept a function of time
// End tangents (catmull_rom) follow the extrapolation so the curve joins it smoothly: 0 with
// `hold` (the curve is C1 into the held value), the end segment's slope with `linear`, and
// the wrapped neighbour with `loop`. monotone's end tangents are one-sided (the end segment's
// slope), as Fritsch-Carlson define them; with `loop` they wrap.
#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "timeline/easing.h"

namespace fracaleido::timeline {

enum class Interpolation { Step, Linear, Smooth, Bezier, CatmullRom, Monotone };
inline constexpr std::array<std::string_view, 6> kInterpolationNames = {"step",   "linear",      "smooth",
                                                                        "bezier", "catmull_rom", "monotone"};

// Outside the keyed range: hold the first/last value, continue the line through the first
// two/last two keys, or repeat the range [first key, last key) forever (a value and the same
// value one period later are the same: make the last key equal the first for a seamless loop).
enum class Extrapolation { Hold, Linear, Loop };
inline constexpr std::array<std::string_view, 3> kExtrapolationNames = {"hold", "linear", "loop"};

// A bezier handle, relative to its key: (seconds, value units). An `out` handle points forward
// in time (dt >= 0), an `in` handle back (dt <= 0).
struct Handle {
  double dt = 0;
  double dv = 0;
};

struct ScalarKey {
  double time = 0;  // seconds
  double value = 0;
  Interpolation interpolation = Interpolation::Linear;  // of the segment to the next key
  Ease ease;
  // bezier only; a missing handle is a third of the segment along catmull_rom's tangent.
  std::optional<Handle> in, out;
};

class ScalarCurve {
 public:
  // At least one key, times strictly increasing (the timeline reader checks both).
  ScalarCurve(std::vector<ScalarKey> keys, Extrapolation extrapolation);

  double at(double timeSeconds) const;

  const std::vector<ScalarKey>& keys() const { return keys_; }

 private:
  double inside(double t) const;  // t0 <= t < tN
  double segment(size_t i, double u) const;

  std::vector<ScalarKey> keys_;
  Extrapolation extrapolation_;
  std::vector<double> times_;       // keys_[k].time, for findSegment
  std::vector<double> catmullRom_;  // tangent at each key, value per second
  std::vector<double> monotone_;
};

// Vectors interpolated component by component (positions, offsets, colours): three curves
// with the same key times, interpolations and eases.
struct VectorHandle {
  double dt = 0;     // seconds
  glm::dvec3 dv{0};  // value units
};
struct VectorKey {
  double time = 0;
  glm::dvec3 value{0};
  Interpolation interpolation = Interpolation::Linear;
  Ease ease;
  std::optional<VectorHandle> in, out;
};

class VectorCurve {
 public:
  VectorCurve(const std::vector<VectorKey>& keys, Extrapolation extrapolation);
  glm::dvec3 at(double timeSeconds) const;

 private:
  std::vector<ScalarCurve> components_;  // x, y, z
};

// ---------------------------------------------------------------------------------------------
// The pieces, shared with the direction and camera-path curves.

// Which segment time t falls in: keys `index` and index+1, u = (t - t_index) / h in [0, 1).
// Requires at least two times and times.front() <= t < times.back().
struct SegmentAt {
  size_t index = 0;
  double u = 0;
};
SegmentAt findSegment(std::span<const double> times, double t);

// t folded into [first, last) for Extrapolation::Loop (first < last).
double loopTime(double t, double first, double last);

// How the tangent at the first and last key is found.
enum class EndTangent { Zero, Secant, Wrap };

// Time-aware finite differences (catmull_rom) and Fritsch-Carlson tangents (monotone), value
// per second, one per key. Wrap treats key N-1 as key 0 one period later (its neighbours are
// keys 1 and N-2).
std::vector<double> catmullRomTangents(std::span<const double> times, std::span<const double> values, EndTangent end);
std::vector<double> monotoneTangents(std::span<const double> times, std::span<const double> values, EndTangent end);

// Cubic Hermite on a segment of duration h: values v0, v1, tangents m0, m1 (per second).
double hermite(double v0, double v1, double m0, double m1, double h, double u);

// The value at u of the Bezier segment from (0, v0) to (h, v1) with handles out0 (from key 0)
// and in1 (into key 1). When the handles reach further in time than the segment lasts they
// are shortened in proportion, as Blender does, so the curve stays a function of time.
double bezierSegment(double v0, double v1, Handle out0, Handle in1, double h, double u);

}  // namespace fracaleido::timeline
