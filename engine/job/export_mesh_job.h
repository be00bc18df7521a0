#pragma once
// `fracaleido export mesh T.yaml (--time T | --frame F | --frames SPEC) -o shape.ply|shape.obj|
// shape.glb [--voxel SIZE] [--bounds auto|x0,y0,z0,x1,y1,z1] [--simplify R]`: the fractal's
// surface as a triangle mesh with normals from the DE gradient and vertex colours from the
// colouring (albedo), for Blender, Houdini and a 3D printer; `export volume ... -o shape.vdb`:
// the same surface as an OpenVDB level set (docs/export.md).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "export/mesh.h"
#include "job/still_job.h"
#include "timeline/overrides.h"

namespace fracaleido::job {

struct MeshExportRequest {
  std::filesystem::path timeline;
  std::vector<timeline::Override> overrides;  // --set, in order
  // A file (.ply, .obj, .glb, .gltf); with `frames`, a pattern with #### (output::FramePattern).
  std::string output;
  std::optional<double> timeSeconds;  // exactly one of timeSeconds / frame / frames
  std::optional<int> frame;
  std::optional<std::string> frames;
  std::optional<float> voxel;                  // world units; default: the bounds' largest side / voxelsAcross
  int voxelsAcross = 256;                      // --voxels: used when `voxel` is not given
  std::optional<std::array<float, 6>> bounds;  // x0 y0 z0 x1 y1 z1; default: found from the DE
  std::optional<float> simplify;               // keep this fraction of the triangles, 0 < R <= 1
  // `export volume`: an OpenVDB level set (.vdb) of the mesh, `bandVoxels` voxels each side.
  bool volume = false;
  float bandVoxels = 3;
  bool overwrite = false;
  uint64_t memoryLimit = 0;  // bytes the band may take; 0: three quarters of the machine's memory
  DeviceChoice device;
  // Where the work is, for a progress bar: a stage's name and its fraction done.
  std::function<void(const std::string& stage, double fraction)> progress;
};

struct MeshFileResult {
  std::filesystem::path path;
  int frame = 0;
  size_t vertices = 0;
  size_t triangles = 0;
  glm::vec3 low{0}, high{0};  // the mesh's bounds, our world's axes
  exporting::EdgeCounts edges;
  size_t bandBlocks = 0;  // blocks of 8^3 voxels sampled
  size_t gridBlocks = 0;  // blocks in the bounds
};

struct MeshExportResult {
  float voxel = 0;
  glm::vec3 boundsLow{0}, boundsHigh{0};
  std::vector<MeshFileResult> files;
  std::vector<std::string> warnings;
  double seconds = 0;
};

// UsageError for bad flags (naming them: -o, --voxel, --bounds, --simplify, --frames) and for a
// band that would not fit `memoryLimit` (suggesting a voxel size); InputError for the timeline;
// Failure for the device and I/O. All checks come before anything is written.
MeshExportResult exportMesh(const MeshExportRequest& request);

}  // namespace fracaleido::job
