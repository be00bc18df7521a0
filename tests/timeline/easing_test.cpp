// Easing functions against Robert Penner's own equations (ActionScript, 2001), transcribed here
// in his four-argument form (t: time, b: begin, c: change, d: duration), one statement per
// assignment (ActionScript evaluates `(t/=d)*t` left to right; C++ does not promise that), so
// the normalised code in engine/timeline/easing.cpp is checked by an independent copy.
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "timeline/easing.h"

namespace fracaleido::timeline {
namespace {

constexpr double PI = std::numbers::pi;
using Penner = std::function<double(double t, double b, double c, double d)>;

double outBounce(double t, double b, double c, double d) {
  t /= d;
  if (t < (1 / 2.75)) return c * (7.5625 * t * t) + b;
  if (t < (2 / 2.75)) {
    t -= (1.5 / 2.75);
    return c * (7.5625 * t * t + .75) + b;
  }
  if (t < (2.5 / 2.75)) {
    t -= (2.25 / 2.75);
    return c * (7.5625 * t * t + .9375) + b;
  }
  t -= (2.625 / 2.75);
  return c * (7.5625 * t * t + .984375) + b;
}
double inBounce(double t, double b, double c, double d) { return c - outBounce(d - t, 0, c, d) + b; }

struct PennerCase {
  std::string name;
  Penner equation;
};

std::vector<PennerCase> pennerEquations() {
  const double s = 1.70158;
  return {
      {"in_quad",
       [](double t, double b, double c, double d) {
         t /= d;
         return c * t * t + b;
       }},
      {"out_quad",
       [](double t, double b, double c, double d) {
         t /= d;
         return -c * t * (t - 2) + b;
       }},
      {"in_out_quad",
       [](double t, double b, double c, double d) {
         t /= d / 2;
         if (t < 1) return c / 2 * t * t + b;
         --t;
         return -c / 2 * (t * (t - 2) - 1) + b;
       }},
      {"in_cubic",
       [](double t, double b, double c, double d) {
         t /= d;
         return c * t * t * t + b;
       }},
      {"out_cubic",
       [](double t, double b, double c, double d) {
         t = t / d - 1;
         return c * (t * t * t + 1) + b;
       }},
      {"in_out_cubic",
       [](double t, double b, double c, double d) {
         t /= d / 2;
         if (t < 1) return c / 2 * t * t * t + b;
         t -= 2;
         return c / 2 * (t * t * t + 2) + b;
       }},
      {"in_quart",
       [](double t, double b, double c, double d) {
         t /= d;
         return c * t * t * t * t + b;
       }},
      {"out_quart",
       [](double t, double b, double c, double d) {
         t = t / d - 1;
         return -c * (t * t * t * t - 1) + b;
       }},
      {"in_out_quart",
       [](double t, double b, double c, double d) {
         t /= d / 2;
         if (t < 1) return c / 2 * t * t * t * t + b;
         t -= 2;
         return -c / 2 * (t * t * t * t - 2) + b;
       }},
      {"in_quint",
       [](double t, double b, double c, double d) {
         t /= d;
         return c * t * t * t * t * t + b;
       }},
      {"out_quint",
       [](double t, double b, double c, double d) {
         t = t / d - 1;
         return c * (t * t * t * t * t + 1) + b;
       }},
      {"in_out_quint",
       [](double t, double b, double c, double d) {
         t /= d / 2;
         if (t < 1) return c / 2 * t * t * t * t * t + b;
         t -= 2;
         return c / 2 * (t * t * t * t * t + 2) + b;
       }},
      {"in_sine", [](double t, double b, double c, double d) { return -c * std::cos(t / d * (PI / 2)) + c + b; }},
      {"out_sine", [](double t, double b, double c, double d) { return c * std::sin(t / d * (PI / 2)) + b; }},
      {"in_out_sine", [](double t, double b, double c, double d) { return -c / 2 * (std::cos(PI * t / d) - 1) + b; }},
      {"in_expo",
       [](double t, double b, double c, double d) { return (t == 0) ? b : c * std::pow(2, 10 * (t / d - 1)) + b; }},
      {"out_expo", [](double t, double b, double c,
                      double d) { return (t == d) ? b + c : c * (-std::pow(2, -10 * t / d) + 1) + b; }},
      {"in_out_expo",
       [](double t, double b, double c, double d) {
         if (t == 0) return b;
         if (t == d) return b + c;
         t /= d / 2;
         if (t < 1) return c / 2 * std::pow(2, 10 * (t - 1)) + b;
         --t;
         return c / 2 * (-std::pow(2, -10 * t) + 2) + b;
       }},
      {"in_circ",
       [](double t, double b, double c, double d) {
         t /= d;
         return -c * (std::sqrt(1 - t * t) - 1) + b;
       }},
      {"out_circ",
       [](double t, double b, double c, double d) {
         t = t / d - 1;
         return c * std::sqrt(1 - t * t) + b;
       }},
      {"in_out_circ",
       [](double t, double b, double c, double d) {
         t /= d / 2;
         if (t < 1) return -c / 2 * (std::sqrt(1 - t * t) - 1) + b;
         t -= 2;
         return c / 2 * (std::sqrt(1 - t * t) + 1) + b;
       }},
      {"in_back",
       [s](double t, double b, double c, double d) {
         t /= d;
         return c * t * t * ((s + 1) * t - s) + b;
       }},
      {"out_back",
       [s](double t, double b, double c, double d) {
         t = t / d - 1;
         return c * (t * t * ((s + 1) * t + s) + 1) + b;
       }},
      {"in_out_back",
       [s](double t, double b, double c, double d) {
         const double k = s * 1.525;
         t /= d / 2;
         if (t < 1) return c / 2 * (t * t * ((k + 1) * t - k)) + b;
         t -= 2;
         return c / 2 * (t * t * ((k + 1) * t + k) + 2) + b;
       }},
      {"in_elastic",
       [](double t, double b, double c, double d) {
         if (t == 0) return b;
         t /= d;
         if (t == 1) return b + c;
         const double p = d * .3, a = c, s4 = p / 4;
         t -= 1;
         return -(a * std::pow(2, 10 * t) * std::sin((t * d - s4) * (2 * PI) / p)) + b;
       }},
      {"out_elastic",
       [](double t, double b, double c, double d) {
         if (t == 0) return b;
         t /= d;
         if (t == 1) return b + c;
         const double p = d * .3, a = c, s4 = p / 4;
         return a * std::pow(2, -10 * t) * std::sin((t * d - s4) * (2 * PI) / p) + c + b;
       }},
      {"in_out_elastic",
       [](double t, double b, double c, double d) {
         if (t == 0) return b;
         t /= d / 2;
         if (t == 2) return b + c;
         const double p = d * (.3 * 1.5), a = c, s4 = p / 4;
         t -= 1;
         if (t < 0) return -.5 * (a * std::pow(2, 10 * t) * std::sin((t * d - s4) * (2 * PI) / p)) + b;
         return a * std::pow(2, -10 * t) * std::sin((t * d - s4) * (2 * PI) / p) * .5 + c + b;
       }},
      {"in_bounce", inBounce},
      {"out_bounce", outBounce},
      {"in_out_bounce",
       [](double t, double b, double c, double d) {
         if (t < d / 2) return inBounce(t * 2, 0, c, d) * .5 + b;
         return outBounce(t * 2 - d, 0, c, d) * .5 + c * .5 + b;
       }},
  };
}

TEST(Easing, MatchesPennersEquationsForEveryCurve) {
  // A segment that does not start at 0 or last 1 (b = 3, c = 5, d = 2), so Penner's own
  // normalisation is exercised too.
  const double b = 3, c = 5, d = 2;
  const std::vector<PennerCase> cases = pennerEquations();
  ASSERT_EQ(cases.size(), 30u) << "10 curves x in/out/in_out";
  for (const PennerCase& pc : cases) {
    const std::optional<Ease> ease = easeFromName(pc.name);
    ASSERT_TRUE(ease) << pc.name;
    for (int i = 0; i <= 200; ++i) {
      const double u = i / 200.0;
      const double expected = (pc.equation(u * d, b, c, d) - b) / c;
      EXPECT_NEAR(applyEase(*ease, u), expected, 1e-12) << pc.name << " at u=" << u;
    }
  }
}

TEST(Easing, EveryCurveStartsAt0AndEndsAt1Exactly) {
  for (std::string_view name : easeNames()) {
    const Ease ease = *easeFromName(name);
    EXPECT_EQ(applyEase(ease, 0), 0.0) << name;
    EXPECT_EQ(applyEase(ease, 1), 1.0) << name;
  }
}

TEST(Easing, InAcceleratesFromRestOutDeceleratesIntoTheKey) {
  const Ease in{EaseCurve::Cubic, EaseDirection::In}, out{EaseCurve::Cubic, EaseDirection::Out};
  EXPECT_DOUBLE_EQ(applyEase(in, 0.5), 0.125);
  EXPECT_DOUBLE_EQ(applyEase(out, 0.5), 0.875);
  // Slow near u = 0 for in, slow near u = 1 for out.
  EXPECT_LT(applyEase(in, 0.1), 0.01);
  EXPECT_GT(applyEase(out, 0.9), 0.99);
  EXPECT_DOUBLE_EQ(applyEase({EaseCurve::Cubic, EaseDirection::InOut}, 0.25), 0.0625);
}

TEST(Easing, BackAndElasticOvershootBounceDoesNot) {
  double backMin = 1, elasticMax = 0, bounceMin = 1, bounceMax = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double u = i / 1000.0;
    backMin = std::min(backMin, applyEase({EaseCurve::Back, EaseDirection::In}, u));
    elasticMax = std::max(elasticMax, applyEase({EaseCurve::Elastic, EaseDirection::Out}, u));
    const double bounce = applyEase({EaseCurve::Bounce, EaseDirection::InOut}, u);
    bounceMin = std::min(bounceMin, bounce), bounceMax = std::max(bounceMax, bounce);
  }
  EXPECT_NEAR(backMin, -0.1, 0.001) << "Penner's s = 1.70158 overshoots by 10 %";
  EXPECT_GT(elasticMax, 1.3);
  EXPECT_GE(bounceMin, 0.0);
  EXPECT_LE(bounceMax, 1.0);
}

TEST(Easing, NamesRoundTrip) {
  EXPECT_EQ(easeNames().size(), 31u);
  EXPECT_EQ(easeNames()[0], "none");
  for (std::string_view name : easeNames()) EXPECT_EQ(easeName(*easeFromName(name)), name);
  EXPECT_FALSE(easeFromName("in_out_cubc"));
  EXPECT_FALSE(easeFromName("cubic"));
  EXPECT_EQ(applyEase(Ease{}, 0.3), 0.3) << "none leaves u alone";
}

}  // namespace
}  // namespace fracaleido::timeline
