#include "export/narrow_band.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <glm/vector_relational.hpp>

namespace fracaleido::exporting {

std::vector<glm::ivec3> findBandBlocks(DistanceField& field, const VoxelGrid& grid, float iso,
                                       const BandProgressCallback& progress) {
  // The octree's top cell covers 2^levels blocks a side.
  const int largest = std::max({grid.blocks.x, grid.blocks.y, grid.blocks.z});
  const int levels = static_cast<int>(std::bit_width(static_cast<unsigned>(largest - 1)));
  std::vector<glm::ivec3> cells{glm::ivec3(0)};
  BandProgress state;
  for (int level = levels; level >= 0; --level) {
    const float side = static_cast<float>(kBlockCells << level) * grid.voxel;  // the cell's side, world units
    const float reach = kBandSafety * side * 0.5f * std::sqrt(3.0f);
    std::vector<glm::vec3> centres;
    centres.reserve(cells.size());
    for (const glm::ivec3& c : cells) centres.push_back(grid.origin + (glm::vec3(c) + 0.5f) * side);
    const std::vector<float> de = field.atPoints(centres);
    state.evaluations += de.size();
    std::vector<glm::ivec3> kept;
    for (size_t i = 0; i < cells.size(); ++i)
      if (de[i] - iso < reach) kept.push_back(cells[i]);
    state.level = level;
    state.kept = kept.size();
    if (progress) progress(state);
    if (level == 0) return kept;
    // The children inside the grid (a cell at level l covers blocks [c 2^l, (c + 1) 2^l)).
    cells.clear();
    const int childBlocks = 1 << (level - 1);
    for (const glm::ivec3& c : kept)
      for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
          for (int x = 0; x < 2; ++x) {
            const glm::ivec3 child = 2 * c + glm::ivec3(x, y, z);
            if (glm::all(glm::lessThan(child * childBlocks, grid.blocks))) cells.push_back(child);
          }
  }
  return {};
}

Band sampleBand(DistanceField& field, const VoxelGrid& grid, float iso, std::vector<glm::ivec3> blocks,
                const std::function<void(size_t)>& progress, size_t batchBlocks) {
  Band band{grid, iso, std::move(blocks), {}};
  band.corners.reserve(band.blocks.size() * kCornersPerBlock);
  for (size_t first = 0; first < band.blocks.size(); first += batchBlocks) {
    const size_t count = std::min(batchBlocks, band.blocks.size() - first);
    const std::vector<float> de =
        field.atBlockCorners(grid.origin, grid.voxel, std::span(band.blocks).subspan(first, count), kBlockCorners);
    for (const float d : de) band.corners.push_back(d - iso);
    if (progress) progress(first + count);
  }
  return band;
}

namespace {
constexpr uint64_t kCells = kBlockCells * kBlockCells * kBlockCells;
constexpr uint64_t kVerticesPerBlock = kCells / 4;
constexpr uint64_t kMeshPerVertex = 3 * sizeof(glm::vec3) + 2 * 3 * sizeof(uint32_t);
}  // namespace

uint64_t bandBytes(size_t blocks) {
  constexpr uint64_t perBlock =
      kCornersPerBlock * sizeof(float) + kCells * sizeof(int32_t) + kVerticesPerBlock * kMeshPerVertex;
  return blocks * perBlock;
}

uint64_t writerCopyBytes(size_t blocks, bool gltf, bool gltfText) {
  if (!gltf) return 0;
  // The writer's converted streams, then tinygltf's buffer of all of them and the indices.
  const uint64_t perVertex = 3 * sizeof(glm::vec3) + kMeshPerVertex + (gltfText ? kMeshPerVertex * 4 / 3 * 2 : 0);
  return blocks * kVerticesPerBlock * perVertex;
}

}  // namespace fracaleido::exporting
