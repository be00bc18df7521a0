#pragma once
// The distance estimator sampled on the device in bulk, for mesh export (engine/export): at the
// corners of voxel blocks (a lattice each, computed on the device, nothing uploaded but the
// blocks' origins) and at given points. The shader compiles once per sampler.
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "fractal/distance_estimator.h"
#include "gpu/context.h"
#include "shader/compiler.h"

namespace fracaleido::render {

class DistanceSampler {
 public:
  DistanceSampler(gpu::Context& context, const shader::ShaderCompiler& compiler, const fractal::FractalParams& params);

  // For each block (integer coordinates b, in blocks of side - 1 voxels), the DE at its side^3
  // corners, corner (i, j, k) at origin + (b (side - 1) + (i, j, k)) voxel, x fastest, blocks
  // one after the other.
  std::vector<float> atBlockCorners(glm::vec3 origin, float voxel, std::span<const glm::ivec3> blocks, int side);

  // The DE at each point.
  std::vector<float> atPoints(std::span<const glm::vec3> points);

 private:
  // inputs[0..header) are shared by every chunk (the lattice); the rest are chunked.
  std::vector<float> run(std::span<const glm::vec4> inputs, size_t header, size_t resultsPerInput, int side);

  gpu::Context& context_;
  gpu::Pipeline pipeline_;
  gpu::Buffer uniforms_;
};

}  // namespace fracaleido::render
