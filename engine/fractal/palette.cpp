#include "fractal/palette.h"

#include <algorithm>
#include <cmath>

#include "core/color_math.h"

namespace fracaleido::fractal {

glm::vec3 paletteColor(const CosinePalette& palette, float t) {
  constexpr float kTwoPi = 6.28318530718f;
  glm::vec3 linear;
  for (int i = 0; i < 3; ++i) {
    // cos(2 pi x) of x reduced to [-0.5, 0.5): GPUs are only accurate for cos in [-pi, pi].
    const float x = palette.c[i] * t + palette.d[i] + 0.5f;
    const float reduced = x - std::floor(x) - 0.5f;
    const float encoded = palette.a[i] + palette.b[i] * std::cos(kTwoPi * reduced);
    linear[i] = srgbToLinear(std::clamp(encoded, 0.0f, 1.0f));
  }
  return linear;
}

glm::vec3 gradientColor(std::span<const GradientStop> stops, float t) {
  if (stops.empty()) return glm::vec3(0);
  GradientStop previous = stops[0];
  if (t <= previous.at) return previous.color;
  for (size_t k = 1; k < stops.size(); ++k) {
    const GradientStop& next = stops[k];
    if (t <= next.at) {
      const float f = (t - previous.at) / (next.at - previous.at);
      return previous.color * (1.0f - f) + next.color * f;  // as GLSL's mix
    }
    previous = next;
  }
  return previous.color;
}

float orbitTrapGradientPosition(glm::vec3 weights) {
  constexpr float kEqual = 0.57735027f;  // 1/sqrt(3)
  const float dominant = std::max({weights.x, weights.y, weights.z});
  return std::clamp((dominant - kEqual) / (1.0f - kEqual), 0.0f, 1.0f);
}

}  // namespace fracaleido::fractal
