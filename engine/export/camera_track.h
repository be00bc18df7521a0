#pragma once
// A timeline's camera baked to one sample per frame, in the form other tools read (glTF, Nuke
// .chan, USD; docs/export.md). Our keys and their easing are not exported: every frame's camera
// is, as a matrix, so no other tool's interpolation or Euler convention can change the path.
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

namespace fracaleido::exporting {

// Which world axis is up, from the timeline's camera.up at the first exported frame: Z when it
// is the largest component and positive, else Y (USD knows only these two).
enum class UpAxis { Y, Z };

struct CameraSample {
  int frame = 0;
  double timeSeconds = 0;
  glm::mat4 cameraToWorld{1.0f};  // scene/camera_matrices.h: looks down -Z, +Y up; in our world
  float fovYDegrees = 60;         // vertical field of view
  float aperture = 0;             // thin-lens radius, world units (0: a pinhole)
  float focusDistance = 1;        // world units along the view axis
};

struct CameraTrack {
  std::vector<CameraSample> samples;  // in frame order, at least one
  double fps = 24;
  glm::ivec2 resolution{1280, 720};
  float farClip = 0;  // the largest of the samples' march max_distance
  UpAxis up = UpAxis::Y;
  std::string toolVersion;   // "Fracaleido 0.1.0"
  std::string timelinePath;  // as the user named it
  std::string timelineHash;
};

UpAxis upAxisOf(glm::vec3 up);

// A Y-up application's world from ours: the identity for Y-up, a quarter turn about X for Z-up
// ((x, y, z) -> (x, z, -y)), which glTF's and Nuke's importers into Blender turn back.
glm::mat4 toYUp(UpAxis up);

// Euler angles in degrees for rotation order ZXY (the rotation R = Ry(y) Rx(x) Rz(z) for column
// vectors: about Z first, then X, then Y; Nuke's default and Blender's Euler order 'ZXY'), each
// chosen within 180 degrees of `previous` so that a track interpolates without a flip.
glm::vec3 eulerZxyDegrees(const glm::mat3& rotation, glm::vec3 previous);

}  // namespace fracaleido::exporting
