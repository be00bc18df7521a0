#pragma once
// The surface as an OpenVDB narrow-band level set (Debian's libopenvdb-dev), for Houdini and
// Blender volumes: a signed distance grid (negative inside) made from the closed mesh by
// OpenVDB's own mesh-to-level-set, so its distances are true distances to the surface.
#include <filesystem>

#include "export/mesh.h"
#include "export/mesh_files.h"

namespace fracaleido::exporting {

// One FloatGrid "surface" of class level set, voxel size info.voxel, `halfWidth` voxels of band
// on each side of the surface; in our world as it is (VDB has no up axis). Metadata: the
// version, timeline, time, voxel size and band width. Written atomically; Failure on I/O.
void writeVdbVolume(const std::filesystem::path& path, const Mesh& mesh, const MeshFileInfo& info, float halfWidth);

}  // namespace fracaleido::exporting
