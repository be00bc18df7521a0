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

}  // namespace fracaleido::fractal
