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
  // For each block (xyz its first corner, w the voxel size), the DE at its side^3 corners
  // (corner (i, j, k) at origin + (i, j, k) w), x fastest, blocks one after the other.
  virtual std::vector<float> atBlockCorners(std::span<const glm::vec4> blocks, int side) = 0;
  virtual std::vector<float> atPoints(std::span<const glm::vec3> points) = 0;
};

}  // namespace fracaleido::exporting
