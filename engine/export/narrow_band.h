#pragma once
// The voxels near the surface, and only those: a sparse narrow band of blocks of kBlockCells^3
// voxels, found from the top down (an octree of blocks: a cell whose centre's DE proves it holds
// no surface is dropped with everything inside it), then the DE at every corner of the blocks
// that remain. Memory follows the surface's area, not the bounds' volume (docs/export.md).
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "export/distance_field.h"

namespace fracaleido::exporting {

inline constexpr int kBlockCells = 8;                  // voxels along a block's side
inline constexpr int kBlockCorners = kBlockCells + 1;  // corners along a block's side
inline constexpr int kCornersPerBlock = kBlockCorners * kBlockCorners * kBlockCorners;

// The voxel lattice: corner (i, j, k) is at origin + (i, j, k) voxel; blocks per axis.
struct VoxelGrid {
  glm::vec3 origin{0};
  float voxel = 1;
  glm::ivec3 blocks{1};
};

// The surface is DE = iso (iso > 0: the DE is positive everywhere, so the level set a little
// above 0 stands for the fractal, as a render's hit threshold does).
struct Band {
  VoxelGrid grid;
  float iso = 0;
  std::vector<glm::ivec3> blocks;  // the kept blocks, in the order their corners are stored
  std::vector<float> corners;      // DE - iso at each block's kCornersPerBlock corners, x fastest
};

// How far a cell's centre DE may be below its half-diagonal and still prove the cell empty: the
// estimators are not exactly 1-Lipschitz, so a margin (the band-versus-every-block test holds it).
inline constexpr float kBandSafety = 1.5f;

// Blocks kept and DE evaluations made, as the search goes (for the progress bar).
struct BandProgress {
  int level = 0;  // 0: the blocks themselves
  size_t kept = 0;
  size_t evaluations = 0;
};
using BandProgressCallback = std::function<void(const BandProgress&)>;

// The blocks that may hold part of the surface DE = iso (no corner sampled yet).
std::vector<glm::ivec3> findBandBlocks(DistanceField& field, const VoxelGrid& grid, float iso,
                                       const BandProgressCallback& progress = {});

// The DE at every corner of `blocks`, in batches of `batchBlocks`; progress(blocksDone).
Band sampleBand(DistanceField& field, const VoxelGrid& grid, float iso, std::vector<glm::ivec3> blocks,
                const std::function<void(size_t)>& progress = {}, size_t batchBlocks = 4096);

// Bytes a band of `blocks` blocks and its mesh take at the most, for the limit checked before
// sampling: the corners, the per-voxel vertex indices, and a mesh of a vertex in every fourth
// voxel (positions, normals, colours and two triangles each; the Menger sponge, the densest
// shipped surface, has one in seven).
uint64_t bandBytes(size_t blocks);

// What a glTF writer adds on top for such a mesh (tinygltf's model holds its own copy of every
// stream, and a .gltf its text in base64 as well); PLY and OBJ stream theirs: 0.
uint64_t writerCopyBytes(size_t blocks, bool gltf, bool gltfText);

}  // namespace fracaleido::exporting
