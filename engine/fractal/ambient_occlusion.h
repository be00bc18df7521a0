#pragma once
// Ambient occlusion from the distance estimator (after Evans 2006, "Fast Approximations for
// Global Illumination on Dynamic Scenes", and Quilez): sample the DE at points along the
// surface normal and count how much closer the surface is there than in free space. It only
// depends on the point, not on the view or the resolution, which makes it the reference HBAO
// is tuned against. GPU twin: shaders/ambient_occlusion_de.glsl.
#include <glm/vec3.hpp>

#include "fractal/distance_estimator.h"

namespace fracaleido::fractal {

struct DeAoSettings {
  float radius = 0.1f;  // world units; <= 0: no occlusion
  int samples = 6;      // along the normal, >= 1
  float strength = 1;   // ao = clamp(1 - strength * occlusion, 0, 1)
};

// |gradient of the DE| at p by central differences with step h: the slope the DE grows with
// away from the surface. A KIFS estimate is a lower bound that grows at ~0.6 near the surface
// (measured on both seed presets), not at 1, so free space has to be measured in its units.
float gradientLength(const DistanceEstimator& de, glm::vec3 p, float h);

// 1 = unoccluded. With d0 = DE(p) and g = `slope` (gradientLength at p), the occluded
// fraction of free space at distance s along the normal is
//   occ(s) = clamp(1 - (DE(p + n s) - d0) / (g s), 0, 1)
// (0 over a flat surface, where the DE grows at g; 1 where the normal runs into a wall), and
//   occlusion = integral_0^R w(s) occ(s) ds / integral_0^R w(s) ds,  w(s) = 2^(-5 s / R),
// Evans' weights (halving every fifth of the radius) made independent of the sample count:
// the midpoint rule with `samples` points s_i = R (i - 1/2) / samples. `normal` must be unit
// length; slope <= 0 (no gradient) gives 1.
float deAmbientOcclusion(const DistanceEstimator& de, glm::vec3 p, glm::vec3 normal, float slope,
                         const DeAoSettings& settings);

}  // namespace fracaleido::fractal
