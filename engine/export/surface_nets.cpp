#include "export/surface_nets.h"

#include "core/errors.h"

#include <array>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

namespace fracaleido::exporting {
namespace {

constexpr int kCellsPerBlock = kBlockCells * kBlockCells * kBlockCells;

uint64_t blockKey(glm::ivec3 b) {
  return static_cast<uint64_t>(b.x) | (static_cast<uint64_t>(b.y) << 21) | (static_cast<uint64_t>(b.z) << 42);
}

int cornerIndex(int x, int y, int z) { return x + kBlockCorners * (y + kBlockCorners * z); }
int cellIndex(int x, int y, int z) { return x + kBlockCells * (y + kBlockCells * z); }

// The cube's 8 corners (bit 0: x, 1: y, 2: z) and its 12 edges as corner pairs.
constexpr std::array<std::array<int, 2>, 12> kCubeEdges = {
    {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

class Extractor {
 public:
  explicit Extractor(const Band& band) : band_(band) {
    blockOf_.reserve(band.blocks.size());
    for (size_t i = 0; i < band.blocks.size(); ++i) blockOf_.emplace(blockKey(band.blocks[i]), i);
    vertexOf_.assign(band.blocks.size() * kCellsPerBlock, -1);
  }

  Mesh run(SurfaceStats* stats) {
    for (size_t b = 0; b < band_.blocks.size(); ++b) placeVertices(b);
    for (size_t b = 0; b < band_.blocks.size(); ++b) connect(b);
    if (stats) stats->openQuads = openQuads_;
    return std::move(mesh_);
  }

 private:
  float corner(size_t block, int x, int y, int z) const {
    return band_.corners[block * kCornersPerBlock + static_cast<size_t>(cornerIndex(x, y, z))];
  }

  void placeVertices(size_t block) {
    const glm::vec3 blockOrigin = band_.grid.origin + glm::vec3(band_.blocks[block] * kBlockCells) * band_.grid.voxel;
    for (int z = 0; z < kBlockCells; ++z)
      for (int y = 0; y < kBlockCells; ++y)
        for (int x = 0; x < kBlockCells; ++x) {
          std::array<float, 8> f{};
          int inside = 0;
          for (int c = 0; c < 8; ++c) {
            f[static_cast<size_t>(c)] = corner(block, x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1));
            inside += f[static_cast<size_t>(c)] < 0;
          }
          if (inside == 0 || inside == 8) continue;
          glm::vec3 sum(0);
          int crossings = 0;
          for (const auto& [a, b] : kCubeEdges) {
            const float fa = f[static_cast<size_t>(a)], fb = f[static_cast<size_t>(b)];
            if ((fa < 0) == (fb < 0)) continue;
            const glm::vec3 pa(a & 1, (a >> 1) & 1, (a >> 2) & 1), pb(b & 1, (b >> 1) & 1, (b >> 2) & 1);
            sum += pa + (pb - pa) * (fa / (fa - fb));
            ++crossings;
          }
          if (mesh_.positions.size() >= static_cast<size_t>(std::numeric_limits<int32_t>::max()))
            throw UsageError("--voxel",
                             "the surface has more than 2^31 vertices at this voxel size: give a larger one");
          const glm::vec3 local = glm::vec3(x, y, z) + sum / static_cast<float>(crossings);
          vertexOf_[block * kCellsPerBlock + static_cast<size_t>(cellIndex(x, y, z))] =
              static_cast<int32_t>(mesh_.positions.size());
          mesh_.positions.push_back(blockOrigin + local * band_.grid.voxel);
        }
  }

  // The vertex of the voxel at global voxel coordinates g, or -1 (not in the band, or no vertex).
  int32_t vertexAt(glm::ivec3 g) const {
    if (glm::any(glm::lessThan(g, glm::ivec3(0)))) return -1;
    const glm::ivec3 b = g / kBlockCells;
    const auto found = blockOf_.find(blockKey(b));
    if (found == blockOf_.end()) return -1;
    const glm::ivec3 l = g - b * kBlockCells;
    return vertexOf_[found->second * kCellsPerBlock + static_cast<size_t>(cellIndex(l.x, l.y, l.z))];
  }

  // Each block owns the edges that start at its own voxels' first corners.
  void connect(size_t block) {
    const glm::ivec3 base = band_.blocks[block] * kBlockCells;
    for (int z = 0; z < kBlockCells; ++z)
      for (int y = 0; y < kBlockCells; ++y)
        for (int x = 0; x < kBlockCells; ++x) {
          const float f0 = corner(block, x, y, z);
          const glm::ivec3 c = base + glm::ivec3(x, y, z);
          for (int k = 0; k < 3; ++k) {
            glm::ivec3 end(x, y, z);
            end[k] += 1;
            const float f1 = corner(block, end.x, end.y, end.z);
            if ((f0 < 0) == (f1 < 0)) continue;
            const int i = (k + 1) % 3, j = (k + 2) % 3;
            glm::ivec3 ei(0), ej(0);
            ei[i] = 1;
            ej[j] = 1;
            // Counter-clockwise seen from +k (i x j = k): outward is +k where the start is inside.
            std::array<int32_t, 4> q = {vertexAt(c - ei - ej), vertexAt(c - ej), vertexAt(c), vertexAt(c - ei)};
            if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[3] < 0) {
              ++openQuads_;
              continue;
            }
            if (f0 >= 0) std::swap(q[1], q[3]);
            addQuad(q);
          }
        }
  }

  void addQuad(const std::array<int32_t, 4>& q) {
    const auto p = [&](int n) { return mesh_.positions[static_cast<size_t>(q[static_cast<size_t>(n)])]; };
    const auto index = [&](int n) { return static_cast<uint32_t>(q[static_cast<size_t>(n)]); };
    if (glm::distance(p(0), p(2)) <= glm::distance(p(1), p(3))) {
      mesh_.indices.insert(mesh_.indices.end(), {index(0), index(1), index(2), index(0), index(2), index(3)});
    } else {
      mesh_.indices.insert(mesh_.indices.end(), {index(0), index(1), index(3), index(1), index(2), index(3)});
    }
  }

  const Band& band_;
  std::unordered_map<uint64_t, size_t> blockOf_;
  std::vector<int32_t> vertexOf_;
  Mesh mesh_;
  size_t openQuads_ = 0;
};

}  // namespace

Mesh extractSurface(const Band& band, SurfaceStats* stats) { return Extractor(band).run(stats); }

}  // namespace fracaleido::exporting
