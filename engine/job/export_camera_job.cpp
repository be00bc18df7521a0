#include "job/export_camera_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "core/version.h"
#include "export/camera_files.h"
#include "job/frame_spec.h"
#include "output/atomic_file.h"
#include "scene/camera_matrices.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

enum class CameraFormat { Gltf, Chan, Usd };

CameraFormat formatOf(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension == ".glb" || extension == ".gltf") return CameraFormat::Gltf;
  if (extension == ".chan") return CameraFormat::Chan;
  if (extension == ".usda") return CameraFormat::Usd;
  throw UsageError("-o", "'" + path.string() +
                             "': expected a camera file ending in .glb, .gltf (glTF 2.0), .chan (Nuke) or .usda (USD)");
}

exporting::CameraTrack bake(const timeline::Timeline& timeline, const std::vector<int>& frames) {
  exporting::CameraTrack track;
  track.fps = timeline.output.fps.value;
  track.toolVersion = std::string("Fracaleido ") + kVersion;
  track.timelinePath = timeline.displayPath;
  track.timelineHash = timeline.contentHash;
  for (const int frame : frames) {
    const double t = timeline::frameTime(timeline, frame);
    const scene::FrameState state = timeline::evaluate(timeline, t);
    if (track.samples.empty()) {
      track.resolution = state.resolution;
      track.up = exporting::upAxisOf(state.camera.up);
    }
    track.farClip = std::max(track.farClip, state.march.maxDistance);  // every frame's march inside it
    const scene::CameraBasis basis = scene::cameraBasis(state.camera, state.resolution);
    track.samples.push_back({.frame = frame,
                             .timeSeconds = t,
                             .cameraToWorld = scene::cameraToWorld(basis),
                             .fovYDegrees = state.camera.fovDegrees,
                             .aperture = state.camera.aperture,
                             .focusDistance = state.camera.focusDistance});
  }
  return track;
}

// What the format cannot hold, said rather than dropped silently.
std::vector<std::string> formatWarnings(CameraFormat format, const exporting::CameraTrack& track) {
  std::vector<std::string> warnings;
  const exporting::CameraSample& first = track.samples.front();
  bool fovChanges = false, lens = false;
  for (const exporting::CameraSample& s : track.samples) {
    fovChanges |= s.fovYDegrees != first.fovYDegrees;
    lens |= s.aperture > 0;
  }
  if (format == CameraFormat::Gltf && fovChanges) {
    char degrees[32];
    std::snprintf(degrees, sizeof(degrees), "%g", static_cast<double>(first.fovYDegrees));
    warnings.push_back("camera.fov changes over the frames, and glTF cannot animate a field of view: wrote frame " +
                       std::to_string(first.frame) + "'s " + degrees +
                       " degrees (a .chan or .usda keeps every frame's)");
  }
  if (format != CameraFormat::Usd && lens)
    warnings.push_back(std::string(format == CameraFormat::Gltf ? "glTF" : "a .chan file") +
                       " has no depth of field: camera.aperture and focus_distance are not in it (a .usda has them)");
  return warnings;
}

}  // namespace

CameraExportResult exportCamera(const CameraExportRequest& request) {
  const CameraFormat format = formatOf(request.output);
  output::refuseToReplace(request.output, request.overwrite);
  output::checkOutputFolder(request.output.parent_path(), "-o");

  const timeline::Timeline timeline = timeline::loadTimelineFile(request.timeline, request.overrides);
  const int count = timeline::frameCount(timeline);
  std::vector<int> frames;
  if (request.frames) {
    frames = parseFrameSpec(*request.frames, count);
  } else {
    for (int f = 0; f < count; ++f) frames.push_back(f);
  }
  const exporting::CameraTrack track = bake(timeline, frames);

  CameraExportResult result;
  for (const timeline::Warning& warning : timeline.warnings) result.warnings.push_back(warning.text());
  for (const std::string& warning : formatWarnings(format, track))
    result.warnings.push_back("fracaleido: warning: -o: " + warning);
  switch (format) {
    case CameraFormat::Gltf:
      exporting::writeGltfCamera(request.output, track);
      break;
    case CameraFormat::Chan:
      exporting::writeChanCamera(request.output, track);
      break;
    case CameraFormat::Usd:
      exporting::writeUsdCamera(request.output, track);
      break;
  }
  result.samples = static_cast<int>(track.samples.size());
  return result;
}

}  // namespace fracaleido::job
