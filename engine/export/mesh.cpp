#include "export/mesh.h"

#include <algorithm>

#include <glm/common.hpp>

namespace fracaleido::exporting {

EdgeCounts countEdges(const std::vector<uint32_t>& indices) {
  // Every triangle's three edges as (low, high) vertex pairs, sorted: a run is one edge's uses.
  // A third of the memory a hash map of edges would take, for meshes of tens of millions.
  std::vector<uint64_t> edges;
  edges.reserve(indices.size());
  for (size_t t = 0; t + 2 < indices.size(); t += 3)
    for (size_t e = 0; e < 3; ++e) {
      const uint64_t a = indices[t + e], b = indices[t + (e + 1) % 3];
      edges.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  EdgeCounts counts;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    const size_t uses = j - i;
    if (uses == 1)
      ++counts.border;
    else if (uses == 2)
      ++counts.shared;
    else
      ++counts.crowded;
    i = j;
  }
  return counts;
}

std::pair<glm::vec3, glm::vec3> bounds(const Mesh& mesh) {
  if (mesh.positions.empty()) return {glm::vec3(0), glm::vec3(0)};
  glm::vec3 low = mesh.positions[0], high = mesh.positions[0];
  for (const glm::vec3& p : mesh.positions) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  return {low, high};
}

}  // namespace fracaleido::exporting
