#pragma once
// Where mesh export gets its distance estimates: the device in the tool (render::DistanceSampler
// behind job/export_mesh_job.cpp), the CPU twin in tests. Batches, because a device wants them.
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace fracaleido::exporting {

class DistanceField {
 public:
  virtual ~DistanceField() = default;
  // For each block (integer coordinates b, in blocks of side - 1 voxels), the DE at its side^3
  // corners, corner (i, j, k) at origin + (b (side - 1) + (i, j, k)) voxel, x fastest, blocks
  // one after the other. A position comes from its lattice index alone: a corner two blocks
  // share is the same point in both, so the two agree on its sign.
  virtual std::vector<float> atBlockCorners(glm::vec3 origin, float voxel, std::span<const glm::ivec3> blocks,
                                            int side) = 0;
  virtual std::vector<float> atPoints(std::span<const glm::vec3> points) = 0;
};

}  // namespace fracaleido::exporting
