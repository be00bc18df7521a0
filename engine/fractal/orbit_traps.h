#pragma once
// The classic orbit traps (as Fragmentarium and Mandelbulber2 colour by them): the smallest
// distance, over the orbit of the distance estimator's iteration, from the orbit to a shape. Points whose orbits pass
// close to the shape get small values; a palette turns the value into a colour. The orbit
// is the point after each whole iteration (operators, then p*scale + offset), iterations
// 1..n, not the starting point itself. GPU twin: distanceEstimateTrapped in shaders/distance.glsl.
#include <glm/vec3.hpp>

namespace fracaleido::fractal {

struct TrapShapes {
  glm::vec3 point{1, 1, 1};        // the point trap's point
  glm::vec3 planeNormal{0, 0, 1};  // the plane trap's plane: unit normal ...
  float planeDistance = 0;         // ... and signed distance from the origin along it
};

// The three trap values of one orbit, each the minimum over iterations 1..n (+inf for n = 0).
struct TrapDistances {
  float origin = 0;  // min |z|
  float plane = 0;   // min |dot(z, planeNormal) - planeDistance|
  float point = 0;   // min |z - point|
};

}  // namespace fracaleido::fractal
