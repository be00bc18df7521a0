#include "scene/albedo.h"

#include <cmath>

#include "fractal/palette.h"

namespace fracaleido::scene {

glm::vec3 albedoAt(const fractal::DistanceEstimator& de, const ColoringState& coloring, glm::vec3 p) {
  const bool gradient = !coloring.gradient.empty();
  if (coloring.mode == ColoringMode::Solid) return coloring.solid;
  if (coloring.mode == ColoringMode::OrbitTrap) {
    const glm::vec3 w = de.orbitTrapWeights(p);
    if (gradient) return fractal::gradientColor(coloring.gradient, fractal::orbitTrapGradientPosition(w));
    return w.x * coloring.colors[0] + w.y * coloring.colors[1] + w.z * coloring.colors[2];
  }
  const fractal::TrapDistances traps = de.trapDistances(p, coloring.traps);
  const float trap = coloring.mode == ColoringMode::OriginTrap  ? traps.origin
                     : coloring.mode == ColoringMode::PlaneTrap ? traps.plane
                                                                : traps.point;
  const float t = trap * coloring.paletteFrequency + coloring.paletteOffset;
  if (gradient) return fractal::gradientColor(coloring.gradient, t - std::floor(t));
  return fractal::paletteColor(coloring.palette, t);
}

}  // namespace fracaleido::scene
