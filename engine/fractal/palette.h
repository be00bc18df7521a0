#pragma once
// Inigo Quilez's cosine palette: colour(t) = a + b * cos(2 pi (c * t + d)), per channel. It
// cycles smoothly (period 1/c), so any trap value maps to a colour without a seam. The
// coefficients are authored like every other colour, in sRGB-encoded values (the palettes
// published for it look right that way): the result is clamped to 0..1 and decoded to linear.
// GPU twin: shaders/palette.glsl.
#include <span>

#include <glm/vec3.hpp>

namespace fracaleido::fractal {

// The default runs from copper through sand to steel blue and never reaches black, which
// would vanish against the default black background.
struct CosinePalette {
  glm::vec3 a{0.55f, 0.5f, 0.45f};  // mean colour
  glm::vec3 b{0.4f, 0.35f, 0.3f};   // amplitude
  glm::vec3 c{1.0f, 1.0f, 1.0f};    // cycles per unit of t
  glm::vec3 d{0.0f, 0.15f, 0.3f};   // phase, in cycles
};

// Scene-linear colour at t.
glm::vec3 paletteColor(const CosinePalette& palette, float t);

// A colour gradient (`coloring.gradient`): stops at increasing positions in 0..1, interpolated
// linearly in linear light; before the first stop its colour, after the last the last's. At a
// stop's position its colour exactly. GPU twin: shaders/coloring.glsl gradientColor().
struct GradientStop {
  float at;
  glm::vec3 color;  // linear
};
inline constexpr int kMaxGradientStops = 8;  // FRAC_MAX_GRADIENT_STOPS
glm::vec3 gradientColor(std::span<const GradientStop> stops, float t);

// Where the orbit trap's weights fall on a gradient: the dominant weight, from 1/sqrt(3)
// (all three equal) to 1 (one alone), stretched over 0..1 (GPU twin: shaders/coloring.glsl).
float orbitTrapGradientPosition(glm::vec3 weights);

}  // namespace fracaleido::fractal
