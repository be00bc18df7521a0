#include "export/mesh.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <unordered_map>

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

void weldCoincidentVertices(Mesh& mesh) {
  const auto key = [](glm::vec3 p) {
    uint32_t bits[3];
    std::memcpy(bits, &p, sizeof bits);
    return std::array<uint32_t, 3>{bits[0], bits[1], bits[2]};
  };
  struct Hash {
    size_t operator()(const std::array<uint32_t, 3>& k) const {
      return (static_cast<size_t>(k[0]) * 73856093u) ^ (static_cast<size_t>(k[1]) * 19349663u) ^
             (static_cast<size_t>(k[2]) * 83492791u);
    }
  };
  std::unordered_map<std::array<uint32_t, 3>, uint32_t, Hash> first;
  first.reserve(mesh.positions.size());
  std::vector<uint32_t> to(mesh.positions.size());
  bool merged = false;
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto [at, inserted] = first.emplace(key(mesh.positions[v]), static_cast<uint32_t>(v));
    to[v] = at->second;
    merged |= !inserted;
  }
  if (!merged) return;
  size_t kept = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = to[mesh.indices[t]], b = to[mesh.indices[t + 1]], c = to[mesh.indices[t + 2]];
    if (a == b || b == c || c == a) continue;
    mesh.indices[kept++] = a;
    mesh.indices[kept++] = b;
    mesh.indices[kept++] = c;
  }
  mesh.indices.resize(kept);
  // Compact: the vertices still used, in order.
  std::vector<uint32_t> compact(mesh.positions.size(), UINT32_MAX);
  size_t used = 0;
  for (uint32_t& index : mesh.indices) {
    if (compact[index] == UINT32_MAX) compact[index] = static_cast<uint32_t>(used++);
    index = compact[index];
  }
  const auto move = [&](std::vector<glm::vec3>& stream) {
    if (stream.empty()) return;
    std::vector<glm::vec3> out(used);
    for (size_t v = 0; v < compact.size(); ++v)
      if (compact[v] != UINT32_MAX) out[compact[v]] = stream[v];
    stream = std::move(out);
  };
  move(mesh.positions);
  move(mesh.normals);
  move(mesh.colors);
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
