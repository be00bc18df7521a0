#include "timeline/spherical.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace fracaleido::timeline {
namespace {

// Below this angle (radians) two directions are the same for slerp and log.
constexpr double kSameDirection = 1e-12;

// A key's neighbour for its tangent: which key, and when (a wrapped one is a period away).
struct Neighbour {
  bool exists = false;
  size_t index = 0;
  double time = 0;
};

}  // namespace

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  // atan2 of |a x b| and a.b: acos(a.b) loses all precision near 0 and 180 degrees.
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

glm::dvec3 slerp(const glm::dvec3& a, const glm::dvec3& b, double u) {
  if (u <= 0) return a;
  if (u >= 1) return b;
  const double omega = angleBetween(a, b);
  if (omega < kSameDirection) return glm::normalize(a + (b - a) * u);
  const double s = std::sin(omega);
  return glm::normalize((std::sin((1 - u) * omega) / s) * a + (std::sin(u * omega) / s) * b);
}

glm::dvec3 sphereLog(const glm::dvec3& base, const glm::dvec3& target) {
  const glm::dvec3 across = target - glm::dot(base, target) * base;
  const double length = glm::length(across);
  if (length < kSameDirection) return glm::dvec3(0);  // the same direction (or opposite: undefined)
  return across * (angleBetween(base, target) / length);
}

glm::dvec3 sphereExp(const glm::dvec3& base, const glm::dvec3& tangent) {
  const double angle = glm::length(tangent);
  if (angle < kSameDirection) return glm::normalize(base + tangent);
  return glm::normalize(std::cos(angle) * base + (std::sin(angle) / angle) * tangent);
}

DirectionCurve::DirectionCurve(std::vector<DirectionKey> keys, Extrapolation extrapolation)
    : keys_(std::move(keys)), extrapolation_(extrapolation) {
  const size_t n = keys_.size();
  for (const DirectionKey& k : keys_) times_.push_back(k.time);
  catmullRom_.assign(n, glm::dvec3(0));
  monotone_.assign(n, glm::dvec3(0));
  if (n < 2) return;
  const double period = times_[n - 1] - times_[0];
  const bool wrap = extrapolation == Extrapolation::Loop;

  const auto previous = [&](size_t k) -> Neighbour {
    if (k > 0) return {true, k - 1, times_[k - 1]};
    if (wrap) return {true, n - 2, times_[n - 2] - period};
    return {};
  };
  const auto following = [&](size_t k) -> Neighbour {
    if (k + 1 < n) return {true, k + 1, times_[k + 1]};
    if (wrap) return {true, 1, times_[1] + period};
    return {};
  };

  for (size_t k = 0; k < n; ++k) {
    const glm::dvec3& p = keys_[k].direction;
    const Neighbour prev = previous(k), next = following(k);
    const glm::dvec3 toNext = next.exists ? sphereLog(p, keys_[next.index].direction) : glm::dvec3(0);
    const glm::dvec3 toPrev = prev.exists ? sphereLog(p, keys_[prev.index].direction) : glm::dvec3(0);
    if (prev.exists && next.exists) {
      catmullRom_[k] = (toNext - toPrev) / (next.time - prev.time);
      // Fritsch-Carlson's bound on the sphere, and no overshoot where the path turns back.
      const double slower =
          std::min(glm::length(toNext) / (next.time - times_[k]), glm::length(toPrev) / (times_[k] - prev.time));
      const double speed = glm::length(catmullRom_[k]);
      if (glm::dot(toNext, -toPrev) < 0)
        monotone_[k] = glm::dvec3(0);
      else
        monotone_[k] = speed > 3 * slower ? catmullRom_[k] * (3 * slower / speed) : catmullRom_[k];
      continue;
    }
    // An open end: the end segment's own angular velocity (one-sided), which catmull_rom uses
    // only when the curve continues (linear extrapolation); with hold it comes to rest.
    const glm::dvec3 secant = next.exists ? toNext / (next.time - times_[k]) : -toPrev / (times_[k] - prev.time);
    monotone_[k] = secant;
    catmullRom_[k] = extrapolation == Extrapolation::Linear ? secant : glm::dvec3(0);
  }
}

glm::dvec3 DirectionCurve::at(double t) const {
  const DirectionKey &first = keys_.front(), &last = keys_.back();
  if (keys_.size() == 1) return first.direction;
  if (extrapolation_ == Extrapolation::Loop) t = loopTime(t, first.time, last.time);
  const bool linear = extrapolation_ == Extrapolation::Linear;
  if (!(t >= first.time)) {
    if (!linear || std::isnan(t)) return first.direction;
    const glm::dvec3 velocity = sphereLog(first.direction, keys_[1].direction) / (keys_[1].time - first.time);
    return sphereExp(first.direction, velocity * (t - first.time));
  }
  if (t >= last.time) {
    if (!linear) return last.direction;
    const DirectionKey& before = keys_[keys_.size() - 2];
    const glm::dvec3 velocity = -sphereLog(last.direction, before.direction) / (last.time - before.time);
    return sphereExp(last.direction, velocity * (t - last.time));
  }
  const SegmentAt at = findSegment(times_, t);
  return segment(at.index, at.u);
}

glm::dvec3 DirectionCurve::segment(size_t i, double u) const {
  const DirectionKey &a = keys_[i], &b = keys_[i + 1];
  const double h = b.time - a.time, e = applyEase(a.ease, u);
  switch (a.interpolation) {
    case Interpolation::Step:
      return a.direction;
    case Interpolation::Linear:
      return slerp(a.direction, b.direction, e);
    case Interpolation::Smooth:
      return slerp(a.direction, b.direction, e * e * (3 - 2 * e));
    case Interpolation::Bezier:
    case Interpolation::CatmullRom:
    case Interpolation::Monotone:
      break;
  }
  const std::vector<glm::dvec3>& w = a.interpolation == Interpolation::Monotone ? monotone_ : catmullRom_;
  // De Casteljau on the sphere: the Bezier control points as directions, lerps as slerps.
  const glm::dvec3 p0 = a.direction, p1 = sphereExp(a.direction, w[i] * (h / 3)),
                   p2 = sphereExp(b.direction, -w[i + 1] * (h / 3)), p3 = b.direction;
  const glm::dvec3 q0 = slerp(p0, p1, e), q1 = slerp(p1, p2, e), q2 = slerp(p2, p3, e);
  return slerp(slerp(q0, q1, e), slerp(q1, q2, e), e);
}

}  // namespace fracaleido::timeline
