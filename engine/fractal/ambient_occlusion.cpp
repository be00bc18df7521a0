#include "fractal/ambient_occlusion.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace fracaleido::fractal {

float gradientLength(const DistanceEstimator& de, glm::vec3 p, float h) {
  const glm::vec3 g{de(p + glm::vec3(h, 0, 0)) - de(p - glm::vec3(h, 0, 0)),
                    de(p + glm::vec3(0, h, 0)) - de(p - glm::vec3(0, h, 0)),
                    de(p + glm::vec3(0, 0, h)) - de(p - glm::vec3(0, 0, h))};
  return glm::length(g) / (2.0f * h);
}

float deAmbientOcclusion(const DistanceEstimator& de, glm::vec3 p, glm::vec3 normal, float slope,
                         const DeAoSettings& settings) {
  if (!(settings.radius > 0.0f) || !(slope > 0.0f) || settings.samples < 1) return 1.0f;
  const float d0 = de(p);
  const float count = static_cast<float>(settings.samples);
  float occlusion = 0.0f, weights = 0.0f;
  for (int i = 0; i < settings.samples; ++i) {
    const float fraction = (static_cast<float>(i) + 0.5f) / count;  // s / R
    const float s = settings.radius * fraction;
    const float weight = std::exp2(-5.0f * fraction);
    occlusion += weight * std::clamp(1.0f - (de(p + normal * s) - d0) / (slope * s), 0.0f, 1.0f);
    weights += weight;
  }
  return std::clamp(1.0f - settings.strength * occlusion / weights, 0.0f, 1.0f);
}

}  // namespace fracaleido::fractal
