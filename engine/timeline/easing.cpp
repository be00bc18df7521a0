#include "timeline/easing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fracaleido::timeline {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kBackOvershoot = 1.70158;  // Penner's s: a 10 % overshoot
constexpr double kBackInOutFactor = 1.525;  // Penner scales s by this for in_out
constexpr double kElasticPeriod = 0.3;      // of the segment
constexpr double kElasticInOutPeriod = 0.3 * 1.5;

// Each curve's `in` form; `out` and `in_out` are derived below, except where Penner wrote
// them out with their own constants (back and elastic in_out).
double easeIn(EaseCurve curve, double u) {
  switch (curve) {
    case EaseCurve::None:
      return u;
    case EaseCurve::Sine:
      return 1 - std::cos(u * kPi / 2);
    case EaseCurve::Quad:
      return u * u;
    case EaseCurve::Cubic:
      return u * u * u;
    case EaseCurve::Quart:
      return u * u * u * u;
    case EaseCurve::Quint:
      return u * u * u * u * u;
    case EaseCurve::Expo:
      return u == 0 ? 0 : std::exp2(10 * (u - 1));
    case EaseCurve::Circ:
      return 1 - std::sqrt(1 - u * u);
    case EaseCurve::Back:
      return u * u * ((kBackOvershoot + 1) * u - kBackOvershoot);
    case EaseCurve::Bounce:
      break;  // defined from its `out` form
    case EaseCurve::Elastic: {
      const double s = kElasticPeriod / 4, v = u - 1;
      return -(std::exp2(10 * v) * std::sin((v - s) * 2 * kPi / kElasticPeriod));
    }
  }
  return 0;
}

double bounceOut(double u) {
  constexpr double k = 7.5625, d = 2.75;
  if (u < 1 / d) return k * u * u;
  if (u < 2 / d) {
    u -= 1.5 / d;
    return k * u * u + 0.75;
  }
  if (u < 2.5 / d) {
    u -= 2.25 / d;
    return k * u * u + 0.9375;
  }
  u -= 2.625 / d;
  return k * u * u + 0.984375;
}

double easeOut(EaseCurve curve, double u) {
  if (curve == EaseCurve::Bounce) return bounceOut(u);
  return 1 - easeIn(curve, 1 - u);
}

double easeInOut(EaseCurve curve, double u) {
  const double twice = 2 * u;
  if (curve == EaseCurve::Back) {
    const double s = kBackOvershoot * kBackInOutFactor;
    if (twice < 1) return twice * twice * ((s + 1) * twice - s) / 2;
    const double v = twice - 2;
    return (v * v * ((s + 1) * v + s) + 2) / 2;
  }
  if (curve == EaseCurve::Elastic) {
    const double p = kElasticInOutPeriod, s = p / 4, v = twice - 1;
    const double wave = std::sin((v - s) * 2 * kPi / p);
    if (twice < 1) return -0.5 * std::exp2(10 * v) * wave;
    return 0.5 * std::exp2(-10 * v) * wave + 1;
  }
  if (curve == EaseCurve::Bounce) {
    if (u < 0.5) return (1 - bounceOut(1 - twice)) / 2;
    return bounceOut(twice - 1) / 2 + 0.5;
  }
  if (twice < 1) return easeIn(curve, twice) / 2;
  return 1 - easeIn(curve, 2 - twice) / 2;
}

std::string_view directionPrefix(EaseDirection direction) {
  switch (direction) {
    case EaseDirection::In:
      return "in_";
    case EaseDirection::Out:
      return "out_";
    case EaseDirection::InOut:
      return "in_out_";
  }
  return "";
}

}  // namespace

double applyEase(Ease ease, double u) {
  u = std::clamp(u, 0.0, 1.0);
  // Exactly the keys at both ends, whatever rounding the formulas do (expo and elastic reach
  // 0 and 1 only approximately).
  if (ease.curve == EaseCurve::None || u == 0 || u == 1) return u;
  switch (ease.direction) {
    case EaseDirection::In:
      return ease.curve == EaseCurve::Bounce ? 1 - bounceOut(1 - u) : easeIn(ease.curve, u);
    case EaseDirection::Out:
      return easeOut(ease.curve, u);
    case EaseDirection::InOut:
      return easeInOut(ease.curve, u);
  }
  return u;
}

const std::array<std::string_view, 31>& easeNames() {
  static const std::array<std::string, 31> names = [] {
    std::array<std::string, 31> out;
    out[0] = "none";
    size_t i = 1;
    for (size_t c = 1; c < kEaseCurveNames.size(); ++c)
      for (EaseDirection d : {EaseDirection::In, EaseDirection::Out, EaseDirection::InOut})
        out[i++] = std::string(directionPrefix(d)) + std::string(kEaseCurveNames[c]);
    return out;
  }();
  static const std::array<std::string_view, 31> views = [] {
    std::array<std::string_view, 31> out;
    for (size_t i = 0; i < names.size(); ++i) out[i] = names[i];
    return out;
  }();
  return views;
}

std::string easeName(Ease ease) {
  if (ease.curve == EaseCurve::None) return "none";
  return std::string(directionPrefix(ease.direction)) + std::string(kEaseCurveNames[static_cast<size_t>(ease.curve)]);
}

std::optional<Ease> easeFromName(std::string_view name) {
  if (name == "none") return Ease{};
  for (size_t c = 1; c < kEaseCurveNames.size(); ++c)
    for (EaseDirection d : {EaseDirection::In, EaseDirection::Out, EaseDirection::InOut}) {
      const Ease ease{static_cast<EaseCurve>(c), d};
      if (easeName(ease) == name) return ease;
    }
  return std::nullopt;
}

}  // namespace fracaleido::timeline
