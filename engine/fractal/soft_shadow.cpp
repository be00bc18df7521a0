#include "fractal/soft_shadow.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace fracaleido::fractal {

ShadowRay shadowRayTowards(glm::vec3 hit, glm::vec3 normal, float threshold, bool point, glm::vec3 directionOrPosition,
                           float maxDistance) {
  ShadowRay ray;
  ray.threshold = threshold;
  ray.origin = hit + normal * threshold;
  if (point) {
    const glm::vec3 d = directionOrPosition - ray.origin;
    ray.end = glm::length(d);
    ray.toLight = ray.end > 0.0f ? d / ray.end : normal;
  } else {
    ray.toLight = -directionOrPosition;
    ray.end = maxDistance;
  }
  ray.facesLight = glm::dot(normal, ray.toLight) > 0.0f;
  return ray;
}

float softShadow(const DistanceEstimator& de, const ShadowRay& ray, const ShadowSettings& settings) {
  if (!ray.facesLight) return 0.0f;
  float end = ray.end;
  if (settings.boundingRadius > 0.0f) {
    // Where the ray leaves the sphere nothing can shadow it any more (from outside, moving away: at once).
    float enter = 0.0f, exit = 0.0f;
    end = insideBound(ray.origin, ray.toLight, settings.boundingRadius, enter, exit) ? std::min(end, exit) : 0.0f;
  }
  float s = 1.0f, t = 0.0f;
  for (int step = 0; step < settings.maxSteps && t < end; ++step) {
    const float h = de(ray.origin + t * ray.toLight);
    if (h < ray.threshold) return 0.0f;
    if (settings.tanHalfSoftness > 0.0f && t > 0.0f) s = std::min(s, h / (t * settings.tanHalfSoftness));
    t += h;
  }
  return std::clamp(s, 0.0f, 1.0f);
}

}  // namespace fracaleido::fractal
