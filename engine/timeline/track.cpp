#include "timeline/track.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "timeline/camera_path.h"
#include "timeline/spherical.h"
#include "timeline/text.h"

namespace fracaleido::timeline {
namespace {

using detail::formatNumber;
using detail::formatSeconds;

// Why a curve left the range of its keys on the segment from `key` (keys[index]): an ease
// that overshoots (back, elastic) whatever the interpolation, or the interpolation itself.
std::string overshootCause(const TrackKey& key, size_t index) {
  const bool easeOvershoots = key.ease.curve == EaseCurve::Back || key.ease.curve == EaseCurve::Elastic;
  if (easeOvershoots)
    return "where keys[" + std::to_string(index) + "]'s ease " + easeName(key.ease) +
           " overshoots (back and elastic eases do; the other eases never leave the keys' range)";
  return "where the curve overshoots its keys (linear and monotone never do)";
}

// The space a number is interpolated in, and back.
struct Space {
  double (*forward)(double);
  double (*inverse)(double);
};

double identity(double v) { return v; }
double logOf(double v) { return std::log(v); }
double expOf(double v) { return std::exp(v); }
// fov in degrees <-> log(tan(fov/2)): equal steps are equal zoom factors, and every value
// maps back into 0..180 degrees.
double logTanHalf(double degrees) { return std::log(std::tan(degrees * std::numbers::pi / 360)); }
double fovFromLogTanHalf(double x) { return std::atan(std::exp(x)) * 360 / std::numbers::pi; }

Space spaceOf(const TrackSettings& s) {
  if (s.value == TrackValue::FovDegrees) return {logTanHalf, fovFromLogTanHalf};
  if (s.space == ValueSpace::Log) return {logOf, expOf};
  return {identity, identity};
}

int componentsOf(TrackValue value) {
  return value == TrackValue::Number || value == TrackValue::Integer || value == TrackValue::FovDegrees ? 1 : 3;
}

// Keys in the interpolation space. A handle's end point (t + dt, v + dv) is mapped, not its
// offset, so handles keep meaning value units in any space (the reader checks the end point
// is a valid value).
std::vector<VectorKey> keysInSpace(const std::vector<TrackKey>& keys, Space space, int components) {
  const auto map = [&](glm::dvec3 v) {
    for (glm::length_t c = 0; c < components; ++c) v[c] = space.forward(v[c]);
    return v;
  };
  const auto mapHandle = [&](const glm::dvec3& value, const std::optional<VectorHandle>& handle) {
    std::optional<VectorHandle> mapped;
    if (handle) mapped = VectorHandle{handle->dt, map(value + handle->dv) - map(value)};
    return mapped;
  };
  std::vector<VectorKey> out;
  for (const TrackKey& k : keys)
    out.push_back(
        {k.timeSeconds, map(k.value), k.interpolation, k.ease, mapHandle(k.value, k.in), mapHandle(k.value, k.out)});
  return out;
}

std::function<glm::dvec3(double)> makeCurve(const std::vector<TrackKey>& keys, const TrackSettings& settings) {
  if (settings.value == TrackValue::Direction) {
    std::vector<DirectionKey> directions;
    for (const TrackKey& k : keys) directions.push_back({k.timeSeconds, k.value, k.interpolation, k.ease});
    auto curve = std::make_shared<const DirectionCurve>(std::move(directions), settings.extrapolate);
    return [curve](double t) { return curve->at(t); };
  }
  const Space space = spaceOf(settings);
  const int components = componentsOf(settings.value);
  std::vector<VectorKey> mapped = keysInSpace(keys, space, components);
  if (settings.value == TrackValue::Point) {
    PointCurve points(std::move(mapped), settings.extrapolate);
    if (!settings.timing) {
      auto curve = std::make_shared<const PointCurve>(std::move(points));
      return [curve](double t) { return curve->at(t); };
    }
    auto curve =
        std::make_shared<const ConstantSpeedPath>(std::move(points), settings.timing->ease, settings.extrapolate);
    return [curve](double t) { return curve->at(t); };
  }
  auto curve = std::make_shared<const VectorCurve>(mapped, settings.extrapolate);
  return [curve, space, components](double t) {
    glm::dvec3 v = curve->at(t);
    for (glm::length_t c = 0; c < components; ++c) v[c] = space.inverse(v[c]);
    return v;
  };
}

}  // namespace

std::string ValueRule::problem(double v) const {
  switch (kind) {
    case Kind::Any:
    case Kind::NonZeroVector:
      return "";
    case Kind::Greater:
      return v > low ? "" : "must be greater than " + formatNumber(low);
    case Kind::AtLeast:
      return v >= low ? "" : "must be at least " + formatNumber(low);
    case Kind::Between:
      return v >= low && v <= high ? "" : "must be between " + formatNumber(low) + " and " + formatNumber(high);
    case Kind::BetweenExclusive:
      return v > low && v < high
                 ? ""
                 : "must be between " + formatNumber(low) + " and " + formatNumber(high) + " (exclusive)";
    case Kind::NonZero:
      return v != 0 ? "" : "must not be zero";
  }
  return "";
}

Track::Track(std::vector<TrackKey> keys, TrackSettings settings)
    : keys_(std::move(keys)), settings_(std::move(settings)), curve_(makeCurve(keys_, settings_)) {}

glm::dvec3 Track::at(double t) const {
  glm::dvec3 v = curve_(t);
  if (settings_.value == TrackValue::Integer) v.x = std::round(v.x);
  check(v, t);
  return v;
}

size_t Track::nearestKey(double t) const {
  size_t best = 0;
  for (size_t k = 1; k < keys_.size(); ++k)
    if (std::abs(keys_[k].timeSeconds - t) < std::abs(keys_[best].timeSeconds - t)) best = k;
  return best;
}

void Track::check(const glm::dvec3& v, double t) const {
  const int components = componentsOf(settings_.value);
  std::string problem, path = settings_.path;
  float got = 0;
  if (settings_.rule.kind == ValueRule::Kind::NonZeroVector) {
    if (glm::length(v) == 0) problem = "must be a non-zero vector";
  } else {
    for (glm::length_t c = 0; c < components && problem.empty(); ++c) {
      problem = settings_.rule.problem(v[c]);
      got = static_cast<float>(v[c]);
      if (!problem.empty() && components > 1) path += "[" + std::to_string(c) + "]";
    }
  }
  if (problem.empty()) return;

  // Where on the track: the key that starts the segment (or the end key beyond the range).
  const TrackKey &first = keys_.front(), &last = keys_.back();
  std::string where;
  const TrackKey* at = &first;
  if (t < first.timeSeconds) {
    where = "before the first key (extrapolated)";
  } else if (t > last.timeSeconds) {
    at = &last;
    where = "after the last key (extrapolated)";
  } else {
    size_t i = 0;
    while (i + 2 < keys_.size() && keys_[i + 1].timeSeconds <= t) ++i;
    at = &keys_[i];
    where = "between keys[" + std::to_string(i) + "] at " + formatSeconds(keys_[i].timeSeconds) + " and keys[" +
            std::to_string(i + 1) + "] at " + formatSeconds(keys_[i + 1].timeSeconds) + ", " + overshootCause(*at, i);
  }
  const std::string value =
      settings_.rule.kind == ValueRule::Kind::NonZeroVector ? detail::formatVector(glm::vec3(v)) : formatNumber(got);
  throw InputError(at->loc, path, problem + ", got " + value + " at " + formatSeconds(t) + ", " + where);
}

}  // namespace fracaleido::timeline
