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
  // Added to every view ray before it is normalised: 0 for a pinhole; for one sample of a thin
  // lens, what throughLens makes.
  glm::vec3 shear{0.0f};
};

// Requires position != lookAt and up not parallel to the view axis (the timeline checks).
CameraBasis cameraBasis(const CameraState& camera, glm::ivec2 resolution);

// One sample of a thin lens (camera.aperture > 0): the camera moved to the point of the lens
// disk `diskPoint` (in the unit disk, x along right, y along up) times the aperture, its view
// rays sheared by minus that offset over the focus distance, so that every ray still meets the
// pinhole's at the focus plane. A point at depth z moves on the film by offset * (1/focus -
// 1/z) (in units of the image plane at depth 1): nothing at the focus distance moves, and
// averaged over the disk a point blurs into the thin lens's circle of confusion, of diameter
// 2 aperture |1/focus - 1/z| there, 2 aperture |z - focus| / focus at its own depth. The rays
// of one sample share one origin, as a pinhole's do (docs/camera.md).
CameraBasis throughLens(CameraBasis basis, const CameraState& camera, glm::vec2 diskPoint);

// Unit direction of the ray through image position (px, py) in pixel units; the centre of
// pixel (x, y) is (x + 0.5, y + 0.5).
glm::vec3 primaryRay(const CameraBasis& basis, glm::ivec2 resolution, float px, float py);

// Angular size of one pixel: 2 tan(fov/2) / height.
float pixelAngle(const CameraBasis& basis, int height);

// The march's hit threshold factor: pixelAngle / detail.
float coneFactor(const CameraBasis& basis, int height, float detail);

}  // namespace fracaleido::scene
