#include "timeline/interpolation.h"

#include <algorithm>
#include <cmath>

namespace fracaleido::timeline {
namespace {

// Bisection steps for the Bezier time equation: 2^-60 of the segment, far below a frame.
constexpr int kBezierSolveSteps = 60;

std::vector<double> slopes(std::span<const double> times, std::span<const double> values) {
  std::vector<double> delta(times.size() - 1);
  for (size_t k = 0; k + 1 < times.size(); ++k) delta[k] = (values[k + 1] - values[k]) / (times[k + 1] - times[k]);
  return delta;
}

// Fritsch-Carlson's three-point start for a tangent between secants d0 (over h0) and d1 (over
// h1): zero at a local extremum or a flat neighbour, else the weighted mean of the secants.
double monotoneStart(double d0, double h0, double d1, double h1) {
  if (d0 * d1 <= 0) return 0;
  return (h1 * d0 + h0 * d1) / (h0 + h1);
}

double cubicBezier(double p0, double p1, double p2, double p3, double s) {
  const double r = 1 - s;
  return r * r * r * p0 + 3 * r * r * s * p1 + 3 * r * s * s * p2 + s * s * s * p3;
}

}  // namespace

SegmentAt findSegment(std::span<const double> times, double t) {
  // The last key time <= t; t < times.back() keeps index within the segments.
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  const size_t index = static_cast<size_t>(std::max<std::ptrdiff_t>(after - times.begin() - 1, 0));
  const size_t last = std::min(index, times.size() - 2);
  const double u = (t - times[last]) / (times[last + 1] - times[last]);
  return {last, std::clamp(u, 0.0, 1.0)};
}

double loopTime(double t, double first, double last) {
  const double period = last - first;
  double r = std::fmod(t - first, period);
  if (r < 0) r += period;
  if (!(r < period)) r = 0;  // rounding of a negative remainder, or NaN
  return first + r;
}

std::vector<double> catmullRomTangents(std::span<const double> times, std::span<const double> values, EndTangent end) {
  const size_t n = times.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  for (size_t k = 1; k + 1 < n; ++k) m[k] = (values[k + 1] - values[k - 1]) / (times[k + 1] - times[k - 1]);
  switch (end) {
    case EndTangent::Zero:
      break;
    case EndTangent::Secant:
      m[0] = (values[1] - values[0]) / (times[1] - times[0]);
      m[n - 1] = (values[n - 1] - values[n - 2]) / (times[n - 1] - times[n - 2]);
      break;
    case EndTangent::Wrap: {
      // Key 0's neighbours: key N-2 one period earlier, and key 1.
      const double period = times[n - 1] - times[0];
      m[0] = (values[1] - values[n - 2]) / (times[1] - (times[n - 2] - period));
      m[n - 1] = m[0];
      break;
    }
  }
  return m;
}

std::vector<double> monotoneTangents(std::span<const double> times, std::span<const double> values, EndTangent end) {
  const size_t n = times.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  const std::vector<double> delta = slopes(times, values);
  const auto h = [&](size_t k) { return times[k + 1] - times[k]; };
  for (size_t k = 1; k + 1 < n; ++k) m[k] = monotoneStart(delta[k - 1], h(k - 1), delta[k], h(k));
  switch (end) {
    case EndTangent::Zero:
      break;
    case EndTangent::Secant:
      m[0] = delta.front();
      m[n - 1] = delta.back();
      break;
    case EndTangent::Wrap:
      m[0] = monotoneStart(delta[n - 2], h(n - 2), delta[0], h(0));
      m[n - 1] = m[0];
      break;
  }
  // Fritsch-Carlson's limit: with alpha = m_k / delta_k and beta = m_{k+1} / delta_k inside
  // the circle alpha^2 + beta^2 <= 9 the cubic is monotone on the segment. Shrinking a
  // tangent never breaks the segment before it, so one pass in order is enough.
  for (size_t k = 0; k + 1 < n; ++k) {
    if (delta[k] == 0) {
      m[k] = m[k + 1] = 0;
      continue;
    }
    const double alpha = m[k] / delta[k], beta = m[k + 1] / delta[k];
    const double r2 = alpha * alpha + beta * beta;
    if (r2 > 9) {
      const double tau = 3 / std::sqrt(r2);
      m[k] = tau * alpha * delta[k];
      m[k + 1] = tau * beta * delta[k];
    }
  }
  if (end == EndTangent::Wrap) {
    // Key N-1 is key 0 one period later: one tangent, the smaller (both segments stay monotone).
    const double shared = std::abs(m[0]) < std::abs(m[n - 1]) ? m[0] : m[n - 1];
    m[0] = m[n - 1] = shared;
  }
  return m;
}

double hermite(double v0, double v1, double m0, double m1, double h, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * v0 + (u3 - 2 * u2 + u) * h * m0 + (-2 * u3 + 3 * u2) * v1 + (u3 - u2) * h * m1;
}

double bezierSegment(double v0, double v1, Handle out0, Handle in1, double h, double u) {
  double a = std::max(out0.dt, 0.0), b = std::max(-in1.dt, 0.0);
  double dv0 = out0.dv, dv1 = in1.dv;
  if (a + b > h) {
    const double k = h / (a + b);
    a *= k, b *= k, dv0 *= k, dv1 *= k;
  }
  // With 0 <= a, b and a + b <= h, x(s) has non-negative Bernstein coefficients in its
  // derivative, so it increases: bisection finds the one s with x(s) = u h.
  const double target = u * h;
  double lo = 0, hi = 1;
  for (int step = 0; step < kBezierSolveSteps; ++step) {
    const double mid = (lo + hi) / 2;
    (cubicBezier(0, a, h - b, h, mid) < target ? lo : hi) = mid;
  }
  const double s = u <= 0 ? 0 : u >= 1 ? 1 : (lo + hi) / 2;
  return cubicBezier(v0, v0 + dv0, v1 + dv1, v1, s);
}

// ---------------------------------------------------------------------------------------------

static EndTangent catmullRomEnds(Extrapolation e) {
  return e == Extrapolation::Hold     ? EndTangent::Zero
         : e == Extrapolation::Linear ? EndTangent::Secant
                                      : EndTangent::Wrap;
}

ScalarCurve::ScalarCurve(std::vector<ScalarKey> keys, Extrapolation extrapolation)
    : keys_(std::move(keys)), extrapolation_(extrapolation) {
  std::vector<double> values;
  for (const ScalarKey& k : keys_) times_.push_back(k.time), values.push_back(k.value);
  catmullRom_ = catmullRomTangents(times_, values, catmullRomEnds(extrapolation));
  monotone_ =
      monotoneTangents(times_, values, extrapolation == Extrapolation::Loop ? EndTangent::Wrap : EndTangent::Secant);
}

double ScalarCurve::at(double t) const {
  const ScalarKey &first = keys_.front(), &last = keys_.back();
  if (keys_.size() == 1) return first.value;
  if (extrapolation_ == Extrapolation::Loop) t = loopTime(t, first.time, last.time);
  const bool linear = extrapolation_ == Extrapolation::Linear;
  if (!(t >= first.time)) {  // also NaN
    if (!linear || std::isnan(t)) return first.value;
    return first.value + (t - first.time) * (keys_[1].value - first.value) / (keys_[1].time - first.time);
  }
  if (t >= last.time) {
    if (!linear) return last.value;
    const ScalarKey& before = keys_[keys_.size() - 2];
    return last.value + (t - last.time) * (last.value - before.value) / (last.time - before.time);
  }
  return inside(t);
}

double ScalarCurve::inside(double t) const {
  const SegmentAt at = findSegment(times_, t);
  return segment(at.index, at.u);
}

double ScalarCurve::segment(size_t i, double u) const {
  const ScalarKey &a = keys_[i], &b = keys_[i + 1];
  const double h = b.time - a.time, e = applyEase(a.ease, u);
  switch (a.interpolation) {
    case Interpolation::Step:
      return a.value;
    case Interpolation::Linear:
      return a.value + (b.value - a.value) * e;
    case Interpolation::Smooth:
      return hermite(a.value, b.value, 0, 0, h, e);
    case Interpolation::CatmullRom:
      return hermite(a.value, b.value, catmullRom_[i], catmullRom_[i + 1], h, e);
    case Interpolation::Monotone:
      return hermite(a.value, b.value, monotone_[i], monotone_[i + 1], h, e);
    case Interpolation::Bezier: {
      const Handle out = a.out.value_or(Handle{h / 3, catmullRom_[i] * h / 3});
      const Handle in = b.in.value_or(Handle{-h / 3, -catmullRom_[i + 1] * h / 3});
      return bezierSegment(a.value, b.value, out, in, h, e);
    }
  }
  return a.value;
}

// ---------------------------------------------------------------------------------------------

VectorCurve::VectorCurve(const std::vector<VectorKey>& keys, Extrapolation extrapolation) {
  for (glm::length_t c = 0; c < 3; ++c) {
    std::vector<ScalarKey> component;
    for (const VectorKey& k : keys) {
      ScalarKey s{k.time, k.value[c], k.interpolation, k.ease, std::nullopt, std::nullopt};
      if (k.in) s.in = Handle{k.in->dt, k.in->dv[c]};
      if (k.out) s.out = Handle{k.out->dt, k.out->dv[c]};
      component.push_back(s);
    }
    components_.emplace_back(std::move(component), extrapolation);
  }
}

glm::dvec3 VectorCurve::at(double t) const {
  return {components_[0].at(t), components_[1].at(t), components_[2].at(t)};
}

}  // namespace fracaleido::timeline
