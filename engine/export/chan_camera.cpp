// The camera as a Nuke .chan file.
#include "core/number_text.h"
#include "export/camera_files.h"
#include "output/atomic_file.h"

namespace fracaleido::exporting {

void writeChanCamera(const std::filesystem::path& path, const CameraTrack& track) {
  const glm::mat4 yUp = toYUp(track.up);
  std::string text;
  glm::vec3 previous(0);
  for (const CameraSample& sample : track.samples) {
    const glm::mat4 m = yUp * sample.cameraToWorld;
    previous = eulerZxyDegrees(glm::mat3(m), previous);
    text += std::to_string(sample.frame);
    for (const float value : {m[3].x, m[3].y, m[3].z, previous.x, previous.y, previous.z, sample.fovYDegrees})
      text += ' ' + shortestNumber(value);
    text += '\n';
  }
  output::writeTextFileAtomically(path, text);
}

}  // namespace fracaleido::exporting
