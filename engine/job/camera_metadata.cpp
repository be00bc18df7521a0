#include "job/camera_metadata.h"

#include "scene/camera_matrices.h"

namespace fracaleido::job {

output::CameraMetadata cameraMetadata(const scene::FrameState& state) {
  const scene::CameraState& camera = state.camera;
  const scene::CameraBasis basis = scene::cameraBasis(camera, state.resolution);
  return {.worldToCamera = scene::exrWorldToCamera(basis),
          .worldToNdc = scene::exrWorldToNdc(basis),
          .position = camera.position,
          .lookAt = camera.lookAt,
          .up = camera.up,
          .fovDegrees = camera.fovDegrees,
          .rollDegrees = camera.rollDegrees,
          .aperture = camera.aperture,
          .focusDistance = camera.focusDistance};
}

}  // namespace fracaleido::job
