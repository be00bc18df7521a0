#include "export/simplify.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace fracaleido::exporting {

size_t simplifyMesh(Mesh& mesh, float ratio, float maxError) {
  if (mesh.indices.empty() || ratio >= 1.0f) return mesh.triangles();
  const auto [low, high] = bounds(mesh);
  const float extent = std::max(glm::length(high - low), 1e-30f);  // meshoptimizer's errors are relative to it
  const size_t target = static_cast<size_t>(std::llround(static_cast<double>(mesh.triangles()) * ratio)) * 3;
  std::vector<uint32_t> kept(mesh.indices.size());
  const size_t count =
      meshopt_simplify(kept.data(), mesh.indices.data(), mesh.indices.size(), &mesh.positions[0].x,
                       mesh.positions.size(), sizeof(glm::vec3), target, maxError / extent, 0, nullptr);
  kept.resize(count);

  // The vertices still used, in first-use order (also good for the GPU's vertex fetch).
  std::vector<uint32_t> remap(mesh.positions.size());
  const size_t vertices =
      meshopt_optimizeVertexFetchRemap(remap.data(), kept.data(), kept.size(), mesh.positions.size());
  meshopt_remapIndexBuffer(kept.data(), kept.data(), kept.size(), remap.data());
  const auto compact = [&](std::vector<glm::vec3>& stream) {
    if (stream.empty()) return;
    std::vector<glm::vec3> out(vertices);
    meshopt_remapVertexBuffer(out.data(), stream.data(), stream.size(), sizeof(glm::vec3), remap.data());
    stream = std::move(out);
  };
  compact(mesh.positions);
  compact(mesh.normals);
  compact(mesh.colors);
  mesh.indices = std::move(kept);
  return mesh.triangles();
}

}  // namespace fracaleido::exporting
