#include "render/distance_sampler.h"

#include <algorithm>
#include <cstring>

#include "core/errors.h"
#include "render/uniforms.h"
#include "shader/codegen.h"

namespace fracaleido::render {
namespace {

constexpr uint32_t kWorkgroupSize = FRAC_LIST_WORKGROUP;  // de_grid.comp's local_size_x

gpu::Pipeline gridPipeline(gpu::Context& context, const shader::ShaderCompiler& compiler,
                           const fractal::FractalParams& params) {
  // The DE's loop runs at least once (shaders/distance.glsl), as the timeline asks.
  if (params.iterations < 1)
    throw InternalError("DistanceSampler: " + std::to_string(params.iterations) + " fractal iterations (at least 1)");
  const shader::CompiledShader compiled = compiler.compile(shader::generateDistanceGridShader(operatorStack(params)));
  return context.createPipeline(
      {"de_grid.comp",
       compiled.spirv,
       {gpu::BindingKind::UniformBuffer, gpu::BindingKind::StorageBuffer, gpu::BindingKind::StorageBuffer},
       sizeof(abi::TilePush)});
}

}  // namespace

DistanceSampler::DistanceSampler(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                 const fractal::FractalParams& params)
    : context_(context),
      pipeline_(gridPipeline(context, compiler, params)),
      uniforms_(context.createBuffer(sizeof(abi::FrameUniforms), gpu::BufferUsage::Uniform)) {
  scene::FrameState frame;
  frame.fractal = params;
  const abi::FrameUniforms u = packFrameUniforms(frame);  // the same packing as a frame's
  std::memcpy(uniforms_.bytes().data(), &u, sizeof u);
}

std::vector<float> DistanceSampler::atBlockCorners(glm::vec3 origin, float voxel, std::span<const glm::ivec3> blocks,
                                                   int side) {
  if (side < 2) throw InternalError("DistanceSampler: " + std::to_string(side) + " corners a side");
  std::vector<glm::vec4> inputs{glm::vec4(origin, voxel)};
  inputs.reserve(blocks.size() + 1);
  for (const glm::ivec3& b : blocks) inputs.emplace_back(glm::vec3(b), 0.0f);
  return run(inputs, 1, static_cast<size_t>(side) * static_cast<size_t>(side) * static_cast<size_t>(side), side);
}

std::vector<float> DistanceSampler::atPoints(std::span<const glm::vec3> points) {
  std::vector<glm::vec4> inputs;
  inputs.reserve(points.size());
  for (const glm::vec3& p : points) inputs.emplace_back(p, 0.0f);
  return run(inputs, 0, 1, 0);
}

std::vector<float> DistanceSampler::run(std::span<const glm::vec4> all, size_t header, size_t resultsPerInput,
                                        int side) {
  std::vector<float> results;
  const std::span<const glm::vec4> inputs = all.subspan(header);
  if (inputs.empty()) return results;
  results.reserve(inputs.size() * resultsPerInput);
  // Chunks of whole inputs within the workgroup-count and storage-buffer limits, at most 16 M
  // results (64 MiB) at a time.
  const gpu::DeviceLimits& limits = context_.limits();
  const size_t maxResults =
      std::min({size_t{limits.maxWorkGroupCount[0]} * kWorkgroupSize,
                static_cast<size_t>(limits.maxStorageBufferBytes / sizeof(float)), size_t{1} << 24});
  const size_t chunk = std::min(inputs.size(), std::max<size_t>(1, maxResults / resultsPerInput));
  gpu::Buffer input = context_.createBuffer((header + chunk) * sizeof(glm::vec4), gpu::BufferUsage::Storage);
  std::memcpy(input.bytes().data(), all.data(), header * sizeof(glm::vec4));
  gpu::Buffer output = context_.createBuffer(chunk * resultsPerInput * sizeof(float), gpu::BufferUsage::Storage);
  const gpu::Resource resources[] = {&uniforms_, &input, &output};
  const gpu::BindGroup bindings = context_.createBindGroup(pipeline_, resources);
  for (size_t first = 0; first < inputs.size(); first += chunk) {
    const size_t count = std::min(chunk, inputs.size() - first);
    std::memcpy(input.bytes().data() + header * sizeof(glm::vec4), inputs.data() + first, count * sizeof(glm::vec4));
    const size_t resultCount = count * resultsPerInput;
    const abi::TilePush push{{static_cast<int>(resultCount), side, 0, 0}};
    const auto groups = static_cast<uint32_t>((resultCount + kWorkgroupSize - 1) / kWorkgroupSize);
    context_.submit("sampling the distance estimator", [&](gpu::Commands& commands) {
      commands.dispatch(pipeline_, bindings, {groups, 1, 1}, push);
      commands.hostReadBarrier();
    });
    const auto* out = reinterpret_cast<const float*>(output.bytes().data());
    results.insert(results.end(), out, out + resultCount);
  }
  return results;
}

}  // namespace fracaleido::render
