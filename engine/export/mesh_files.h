#pragma once
// The mesh writers, one per format, chosen by the caller from the extension; each writes
// atomically (output/atomic_file.h) and throws Failure on I/O errors. docs/export.md.
#include <filesystem>
#include <string>

#include "export/camera_track.h"
#include "export/mesh.h"

namespace fracaleido::exporting {

struct MeshFileInfo {
  std::string toolVersion;   // "Fracaleido 0.1.0"
  std::string timelinePath;  // as the user named it
  double timeSeconds = 0;
  float voxel = 0;        // the voxel size, world units
  UpAxis up = UpAxis::Y;  // glTF and OBJ are written Y-up (toYUp), PLY in our world as it is
};

// Binary little-endian PLY: x y z, nx ny nz (float), red green blue (uchar, sRGB-encoded), and
// faces as uchar-counted int lists; the version, timeline and voxel size as comments.
void writePlyMesh(const std::filesystem::path& path, const Mesh& mesh, const MeshFileInfo& info);

// Wavefront OBJ: `v x y z r g b` (colour 0..1 sRGB-encoded, the common extension Blender reads),
// `vn`, `f a//a b//b c//c`; Y-up; a comment header.
void writeObjMesh(const std::filesystem::path& path, const Mesh& mesh, const MeshFileInfo& info);

// glTF 2.0 (.glb binary, .gltf JSON with the buffer embedded): one mesh with POSITION, NORMAL,
// COLOR_0 (linear float RGB, as glTF defines vertex colours) and 32-bit indices; Y-up.
void writeGltfMesh(const std::filesystem::path& path, const Mesh& mesh, const MeshFileInfo& info);

}  // namespace fracaleido::exporting
