#pragma once
// The sRGB transfer function (IEC 61966-2-1), used to decode colours authored in a timeline
// (what a colour picker shows) into the scene-linear working space.
#include <cmath>
#include <glm/vec3.hpp>

namespace fracaleido {

inline float srgbToLinear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

inline float linearToSrgb(float linear) {
  if (linear <= 0.0031308f) return linear * 12.92f;
  return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

inline glm::vec3 srgbToLinear(glm::vec3 c) { return {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b)}; }

}  // namespace fracaleido
