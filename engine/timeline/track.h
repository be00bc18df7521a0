#pragma once
// A keyframe track: the keys of one timeline value, how they are interpolated, and the rule
// its evaluated values must keep. No YAML here (engine/timeline/track_reader.cpp reads one).
//
// What the value is decides the maths (docs/timeline-format.md):
//   Number, Integer, Vector   component by component (interpolation.h); Integer is rounded
//                             to the nearest integer after interpolation
//   Point                     a vector whose catmull_rom is centripetal (camera_path.h):
//                             camera.position and camera.look_at
//   Direction                 on the unit sphere (spherical.h)
//   FovDegrees                a number interpolated in log(tan(fov/2)): zooming feels even
// `space: log` interpolates log(value) instead (scale-like numbers).
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "core/errors.h"
#include "timeline/interpolation.h"

namespace fracaleido::timeline {

enum class TrackValue { Number, Integer, Vector, Point, Direction, FovDegrees };
enum class ValueSpace { Linear, Log };
inline constexpr std::array<std::string_view, 2> kValueSpaceNames = {"linear", "log"};

// What a value must satisfy, checked on every key as it is read and on every evaluated value
// (a catmull_rom or bezier curve, an overshooting ease or linear extrapolation can leave the
// range its keys are in). Vectors are checked per component, except NonZeroVector.
struct ValueRule {
  enum class Kind { Any, Greater, AtLeast, Between, BetweenExclusive, NonZero, NonZeroVector };
  Kind kind = Kind::Any;
  double low = 0;
  double high = 0;

  static ValueRule any() { return {}; }
  static ValueRule greater(double bound) { return {Kind::Greater, bound, 0}; }
  static ValueRule atLeast(double bound) { return {Kind::AtLeast, bound, 0}; }
  static ValueRule between(double lo, double hi) { return {Kind::Between, lo, hi}; }
  static ValueRule betweenExclusive(double lo, double hi) { return {Kind::BetweenExclusive, lo, hi}; }
  static ValueRule nonZero() { return {Kind::NonZero, 0, 0}; }
  static ValueRule nonZeroVector() { return {Kind::NonZeroVector, 0, 0}; }

  // "must be greater than 0" when `value` breaks the rule, else "".
  std::string problem(double value) const;
};

// camera.path: {speed: constant}: the position track re-timed by arc length.
struct PathTiming {
  Ease ease;  // of the fraction of the path covered between the first and the last key
};

struct TrackKey {
  double timeSeconds = 0;
  glm::dvec3 value{0};                                  // a number in x; as authored (degrees, sRGB), directions unit
  Interpolation interpolation = Interpolation::Linear;  // of the segment to the next key
  Ease ease;
  std::optional<VectorHandle> in, out;  // bezier handles, value units (numbers in dv.x)
  FileLoc loc;                          // the key in the file
};

struct TrackSettings {
  TrackValue value = TrackValue::Number;
  Extrapolation extrapolate = Extrapolation::Hold;
  ValueSpace space = ValueSpace::Linear;
  std::string path;  // "camera.fov": names the value in messages
  ValueRule rule;
  std::optional<PathTiming> timing;  // Point tracks only
};

class Track {
 public:
  // Keys as the reader checked them: at least one, times strictly increasing, values within
  // the rule (and > 0 with space: log), consecutive directions not opposite.
  Track(std::vector<TrackKey> keys, TrackSettings settings);

  // The value at timeSeconds (integers rounded). Throws InputError, located at the key that
  // starts the segment, when the value breaks the rule there.
  glm::dvec3 at(double timeSeconds) const;

  const std::vector<TrackKey>& keys() const { return keys_; }
  const TrackSettings& settings() const { return settings_; }
  // The index of the key nearest in time to timeSeconds.
  size_t nearestKey(double timeSeconds) const;

 private:
  void check(const glm::dvec3& value, double timeSeconds) const;

  std::vector<TrackKey> keys_;
  TrackSettings settings_;
  std::function<glm::dvec3(double)> curve_;
};

}  // namespace fracaleido::timeline
