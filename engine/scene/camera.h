#pragma once
// Camera basis and primary rays, shared by the GPU uniforms and the CPU reference.
// Pixel (x, y), y down, looks along forward + sx*tan(fov/2)*aspect*right + sy*tan(fov/2)*up'
// with sx = (x+0.5)/W*2-1, sy = 1-(y+0.5)/H*2; right = normalize(forward x up), up' = right x forward,
// then right/up' turned by roll about forward.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/frame_state.h"

namespace fracaleido::scene {

struct CameraBasis {
  glm::vec3 position;
  glm::vec3 forward;  // unit view axis
  glm::vec3 right;    // unit
  glm::vec3 up;       // unit, orthogonal to forward and right
  float tanHalfFov;   // tan(vertical fov / 2)
  float aspect;       // width / height
};

// Requires position != lookAt and up not parallel to the view axis (the timeline checks).
CameraBasis cameraBasis(const CameraState& camera, glm::ivec2 resolution);

// Unit direction of the ray through image position (px, py) in pixel units; the centre of
// pixel (x, y) is (x + 0.5, y + 0.5).
glm::vec3 primaryRay(const CameraBasis& basis, glm::ivec2 resolution, float px, float py);

// Angular size of one pixel: 2 tan(fov/2) / height.
float pixelAngle(const CameraBasis& basis, int height);

// The march's hit threshold factor: pixelAngle / detail.
float coneFactor(const CameraBasis& basis, int height, float detail);

}  // namespace fracaleido::scene
