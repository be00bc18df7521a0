#pragma once
// Inigo Quilez's cosine palette: colour(t) = a + b * cos(2 pi (c * t + d)), per channel. It
// cycles smoothly (period 1/c), so any trap value maps to a colour without a seam. The
// coefficients are authored like every other colour, in sRGB-encoded values (the palettes
// published for it look right that way): the result is clamped to 0..1 and decoded to linear.
// GPU twin: shaders/palette.glsl.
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

}  // namespace fracaleido::fractal
