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

  // For each block (xyz its first corner, w the voxel size), the DE at its side^3 corners
  // (corner (i, j, k) at origin + (i, j, k) w), x fastest, blocks one after the other.
  std::vector<float> atBlockCorners(std::span<const glm::vec4> blocks, int side);

  // The DE at each point.
  std::vector<float> atPoints(std::span<const glm::vec3> points);

 private:
  std::vector<float> run(std::span<const glm::vec4> inputs, size_t resultsPerInput, int side);

  gpu::Context& context_;
  gpu::Pipeline pipeline_;
  gpu::Buffer uniforms_;
};

}  // namespace fracaleido::render
