#pragma once
// `fracaleido export camera T.yaml -o cam.glb|cam.gltf|cam.chan|cam.usda [--frames SPEC]`: the
// timeline's camera baked to one sample per frame for Blender, Nuke and Houdini (docs/export.md).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "timeline/overrides.h"

namespace fracaleido::job {

struct CameraExportRequest {
  std::filesystem::path timeline;
  std::vector<timeline::Override> overrides;  // --set, in order
  std::filesystem::path output;               // the format follows the extension
  std::optional<std::string> frames;          // a frame spec (job/frame_spec.h); every frame when none
  bool overwrite = false;
};

struct CameraExportResult {
  int samples = 0;
  std::vector<std::string> warnings;  // the timeline's, and what the format cannot hold
};

// UsageError("-o", ...) for an extension that is not a camera format or an existing file without
// `overwrite`, ("--frames", ...) for a bad spec; InputError for a timeline error (at any exported
// frame's time); Failure for I/O. Nothing is written unless all frames evaluate.
CameraExportResult exportCamera(const CameraExportRequest& request);

}  // namespace fracaleido::job
