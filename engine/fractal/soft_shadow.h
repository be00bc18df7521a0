#pragma once
// Soft shadows by sphere tracing towards a light with Quilez's penumbra: the CPU twin of
// shaders/shadow.glsl, which the shadow pass (shaders/shadow.comp) runs for every hit and
// every light with shadows. docs/shading.md, "Shadows", has the rule and the pictures.
#include <glm/vec3.hpp>

#include "fractal/distance_estimator.h"

namespace fracaleido::fractal {

// One hit's ray towards one light.
struct ShadowRay {
  glm::vec3 origin;         // the hit lifted off the surface along its normal by `threshold`
  glm::vec3 toLight;        // unit
  float end = 0;            // where the light is: max_distance (directional) or its distance (point)
  float threshold = 0;      // the hit threshold at the hit: occluded where the DE falls below it
  bool facesLight = false;  // false where the surface faces away from the light: in its own shadow
};

// The ray from a hit at `hit` with unit normal `normal` and hit threshold `threshold` towards a
// directional light travelling along `direction` (unit) or, with `point`, a point light at
// `position`; `maxDistance` is the march's.
ShadowRay shadowRayTowards(glm::vec3 hit, glm::vec3 normal, float threshold, bool point, glm::vec3 directionOrPosition,
                           float maxDistance);

struct ShadowSettings {
  int maxSteps = 200;            // the march's max_steps: a ray still going then is not shadowed
  float boundingRadius = 0.0f;   // fractal::boundingRadius: the ray ends where it leaves it; 0 = none
  float tanHalfSoftness = 0.0f;  // tan(softness / 2), softness the light's angular diameter; 0 = hard
};

// s in 0..1, 1 lit: 0 where the surface faces away or the DE falls below the threshold along the
// ray; else (softness > 0) min over the steps of h / (t tan(softness / 2)), clamped to 1, where
// h is the DE at distance t along the ray; hard shadows are 0 or 1.
float softShadow(const DistanceEstimator& de, const ShadowRay& ray, const ShadowSettings& settings);

}  // namespace fracaleido::fractal
