#include "timeline/camera_path.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace fracaleido::timeline {
namespace {

// Arc length: the keyed time range cut into this many pieces, each integrated with 5-point
// Gauss-Legendre. Within a piece a camera path is smooth (but for a kink at a key between
// linear segments), so the length is exact to far below what a frame can show.
constexpr int kPieces = 512;
constexpr std::array<double, 5> kGaussNodes = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                               0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                                 0.4786286704993665, 0.2369268850561891};
constexpr int kNewtonSteps = 40;

glm::dvec3 hermite3(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& m0, const glm::dvec3& m1, double h,
                    double u) {
  return {hermite(p0.x, p1.x, m0.x, m1.x, h, u), hermite(p0.y, p1.y, m0.y, m1.y, h, u),
          hermite(p0.z, p1.z, m0.z, m1.z, h, u)};
}

EndTangent rateEnds(Extrapolation e) {
  return e == Extrapolation::Hold     ? EndTangent::Zero
         : e == Extrapolation::Linear ? EndTangent::Secant
                                      : EndTangent::Wrap;
}

}  // namespace

PointCurve::PointCurve(std::vector<VectorKey> keys, Extrapolation extrapolation)
    : keys_(std::move(keys)), extrapolation_(extrapolation), components_(keys_, extrapolation) {
  const size_t n = keys_.size();
  for (const VectorKey& k : keys_) times_.push_back(k.time);
  knots_.assign(n, 0.0);
  for (size_t i = 1; i < n; ++i)
    knots_[i] = knots_[i - 1] + std::sqrt(glm::length(keys_[i].value - keys_[i - 1].value));
  knotRates_ = monotoneTangents(times_, knots_, rateEnds(extrapolation));

  // Barry-Goldman tangents in s. A neighbour at the same place as the key (a camera that
  // pauses) has no knot interval: the tangent then comes from the other side alone.
  const bool wrap = extrapolation == Extrapolation::Loop && n > 2;
  knotTangents_.assign(n, glm::dvec3(0));
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3& p = keys_[i].value;
    const bool hasPrev = i > 0 || wrap, hasNext = i + 1 < n || wrap;
    // Only a looping path wraps round to the other end (and needs n > 2 to have one): a single
    // key would otherwise index keys_[n - 2] = keys_[-1] (found by tests/fuzz/timeline_fuzz).
    const glm::dvec3 prev = i > 0 ? keys_[i - 1].value : wrap ? keys_[n - 2].value : p;
    const glm::dvec3 next = i + 1 < n ? keys_[i + 1].value : wrap ? keys_[1].value : p;
    const double dPrev = hasPrev ? std::sqrt(glm::length(p - prev)) : 0;
    const double dNext = hasNext ? std::sqrt(glm::length(next - p)) : 0;
    if (dPrev > 0 && dNext > 0)
      knotTangents_[i] = (p - prev) / dPrev - (next - prev) / (dPrev + dNext) + (next - p) / dNext;
    else if (dNext > 0)
      knotTangents_[i] = (next - p) / dNext;
    else if (dPrev > 0)
      knotTangents_[i] = (p - prev) / dPrev;
  }
}

glm::dvec3 PointCurve::at(double t) const {
  if (keys_.size() == 1) return keys_[0].value;
  if (extrapolation_ == Extrapolation::Loop) t = loopTime(t, times_.front(), times_.back());
  if (!(t >= times_.front()) || t >= times_.back()) return components_.at(t);  // hold or linear
  const SegmentAt at = findSegment(times_, t);
  if (keys_[at.index].interpolation != Interpolation::CatmullRom) return components_.at(t);
  return centripetal(at.index, at.u);
}

glm::dvec3 PointCurve::centripetal(size_t i, double u) const {
  const double h = times_[i + 1] - times_[i], e = applyEase(keys_[i].ease, u);
  const double ds = knots_[i + 1] - knots_[i];
  if (ds == 0) return keys_[i].value;  // the camera stays where it is for this segment
  const double s = hermite(knots_[i], knots_[i + 1], knotRates_[i], knotRates_[i + 1], h, e);
  const double v = std::clamp((s - knots_[i]) / ds, 0.0, 1.0);
  return hermite3(keys_[i].value, keys_[i + 1].value, knotTangents_[i], knotTangents_[i + 1], ds, v);
}

// ---------------------------------------------------------------------------------------------

ConstantSpeedPath::ConstantSpeedPath(PointCurve curve, Ease ease, Extrapolation extrapolation)
    : curve_(std::move(curve)), ease_(ease), extrapolation_(extrapolation) {
  const double first = curve_.firstTime(), last = curve_.lastTime();
  pieceTimes_.push_back(first);
  cumulative_.push_back(0);
  if (!(last > first)) return;
  for (int j = 1; j <= kPieces; ++j) {
    const double t = first + (last - first) * j / kPieces;
    cumulative_.push_back(cumulative_.back() + lengthBetween(pieceTimes_.back(), t));
    pieceTimes_.push_back(t);
  }
}

double ConstantSpeedPath::speed(double t) const {
  // Central differences: the step is far below any feature of a path yet far above rounding.
  const double step = 1e-6 * std::max(1.0, curve_.lastTime() - curve_.firstTime());
  return glm::length(curve_.at(t + step) - curve_.at(t - step)) / (2 * step);
}

double ConstantSpeedPath::lengthBetween(double from, double to) const {
  const double half = (to - from) / 2, mid = (from + to) / 2;
  double sum = 0;
  for (size_t k = 0; k < kGaussNodes.size(); ++k) sum += kGaussWeights[k] * speed(mid + half * kGaussNodes[k]);
  return sum * half;
}

// Newton's method on the arc length inside one piece, falling back to bisection where the
// speed is (almost) zero or a step leaves the piece (Newton alone gives NaNs on real paths).
double ConstantSpeedPath::timeAtLength(double target) const {
  const auto after = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
  const size_t j = std::min(static_cast<size_t>(std::max<std::ptrdiff_t>(after - cumulative_.begin() - 1, 0)),
                            pieceTimes_.size() - 2);
  double lo = pieceTimes_[j], hi = pieceTimes_[j + 1];
  const double pieceLength = cumulative_[j + 1] - cumulative_[j];
  double t = pieceLength > 0 ? lo + (hi - lo) * (target - cumulative_[j]) / pieceLength : lo;
  for (int step = 0; step < kNewtonSteps; ++step) {
    const double error = cumulative_[j] + lengthBetween(pieceTimes_[j], t) - target;
    if (std::abs(error) <= 1e-12 * std::max(1.0, length())) break;
    (error > 0 ? hi : lo) = t;
    const double v = speed(t);
    const double newton = v > 0 ? t - error / v : lo - 1;
    t = newton > lo && newton < hi ? newton : (lo + hi) / 2;
  }
  return t;
}

glm::dvec3 ConstantSpeedPath::at(double t) const {
  const double first = curve_.firstTime(), last = curve_.lastTime();
  if (!(last > first) || length() == 0) return curve_.at(first);
  double fraction = (t - first) / (last - first);
  if (extrapolation_ == Extrapolation::Loop) fraction -= std::floor(fraction);
  if (std::isnan(fraction)) fraction = 0;
  if (fraction < 0 || fraction > 1) {
    const bool before = fraction < 0;
    const glm::dvec3 end = curve_.at(before ? first : last);
    if (extrapolation_ != Extrapolation::Linear) return end;
    // Straight on along the end direction, at the path's speed.
    const double nudge = 1e-6 * (last - first);
    const glm::dvec3 inward = curve_.at(before ? first + nudge : last - nudge);
    const glm::dvec3 outward = glm::length(end - inward) > 0 ? glm::normalize(end - inward) : glm::dvec3(0);
    const double beyond = (before ? -fraction : fraction - 1) * length();
    return end + outward * beyond;
  }
  return curve_.at(timeAtLength(applyEase(ease_, fraction) * length()));
}

}  // namespace fracaleido::timeline
