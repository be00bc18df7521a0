#include "export/volume_file.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>

#include <mutex>

#include "core/errors.h"
#include "output/atomic_file.h"

namespace fracaleido::exporting {

void writeVdbVolume(const std::filesystem::path& path, const Mesh& mesh, const MeshFileInfo& info, float halfWidth) {
  static std::once_flag initialised;
  std::call_once(initialised, [] { openvdb::initialize(); });

  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions) points.emplace_back(p.x, p.y, p.z);
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles());
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
    triangles.emplace_back(mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]);
  const openvdb::math::Transform::Ptr transform =
      openvdb::math::Transform::createLinearTransform(static_cast<double>(info.voxel));
  openvdb::FloatGrid::Ptr grid =
      openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*transform, points, triangles, halfWidth);
  grid->setName("surface");
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  grid->insertMeta("fracaleido:version", openvdb::StringMetadata(info.toolVersion));
  grid->insertMeta("fracaleido:timeline", openvdb::StringMetadata(info.timelinePath));
  grid->insertMeta("fracaleido:timeSeconds", openvdb::DoubleMetadata(info.timeSeconds));
  grid->insertMeta("fracaleido:voxel", openvdb::FloatMetadata(info.voxel));
  grid->insertMeta("fracaleido:bandWidthVoxels", openvdb::FloatMetadata(halfWidth));

  output::AtomicFile file(path);
  try {
    openvdb::io::File out(file.tempPath().string());
    out.write({grid});
    out.close();
  } catch (const openvdb::Exception& e) {
    throw Failure("cannot write '" + path.string() + "': " + e.what());
  }
  file.commit();
}

}  // namespace fracaleido::exporting
