#pragma once
// The surface colour at a point before lighting, as the renderer's albedo AOV has it: the CPU
// twin of shaders/coloring.glsl albedoFromTrap, for what has no pixels (mesh vertex colours).
#include <glm/vec3.hpp>

#include "fractal/distance_estimator.h"
#include "scene/frame_state.h"

namespace fracaleido::scene {

// Linear RGB. `de` is the frame's distance estimator (its orbit gives the trap values).
glm::vec3 albedoAt(const fractal::DistanceEstimator& de, const ColoringState& coloring, glm::vec3 p);

}  // namespace fracaleido::scene
