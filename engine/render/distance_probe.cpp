#include "render/distance_probe.h"

#include <algorithm>
#include <cstring>

#include "render/uniforms.h"
#include "shader/codegen.h"

namespace fracaleido::render {
namespace {
constexpr uint32_t kProbeWorkgroupSize = 64;  // distance_probe.comp's local_size_x
}

std::vector<glm::vec4> probeDistance(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                     const fractal::FractalParams& params, std::span<const glm::vec3> points) {
  if (points.empty()) return {};
  const shader::CompiledShader compiled = compiler.compile(shader::generateDistanceProbeShader(operatorStack(params)));
  const gpu::Pipeline pipeline = context.createPipeline(
      {"distance_probe.comp", compiled.spirv,
       {gpu::BindingKind::UniformBuffer, gpu::BindingKind::StorageBuffer, gpu::BindingKind::StorageBuffer},
       sizeof(abi::TilePush)});

  // The same packing as a frame: only the fractal part matters to the probe.
  scene::FrameState frame;
  frame.fractal = params;
  const abi::FrameUniforms u = packFrameUniforms(frame);
  gpu::Buffer uniforms = context.createBuffer(sizeof u, gpu::BufferUsage::Uniform);
  std::memcpy(uniforms.bytes().data(), &u, sizeof u);

  // Chunks that respect the workgroup-count and storage-buffer limits (4M points on lavapipe).
  const gpu::DeviceLimits& limits = context.limits();
  const size_t chunk = std::min({points.size(), size_t{limits.maxWorkGroupCount[0]} * kProbeWorkgroupSize,
                                 static_cast<size_t>(limits.maxStorageBufferBytes / sizeof(glm::vec4))});
  gpu::Buffer input = context.createBuffer(chunk * sizeof(glm::vec4), gpu::BufferUsage::Storage);
  gpu::Buffer output = context.createBuffer(chunk * sizeof(glm::vec4), gpu::BufferUsage::Storage);
  const gpu::Resource resources[] = {&uniforms, &input, &output};
  const gpu::BindGroup bindings = context.createBindGroup(pipeline, resources);

  std::vector<glm::vec4> results(points.size());
  for (size_t first = 0; first < points.size(); first += chunk) {
    const size_t count = std::min(chunk, points.size() - first);
    auto* in = reinterpret_cast<glm::vec4*>(input.bytes().data());
    for (size_t i = 0; i < count; ++i) in[i] = glm::vec4(points[first + i], 1.0f);
    const abi::TilePush push{{static_cast<int>(count), 0, 0, 0}};
    const auto groups = static_cast<uint32_t>((count + kProbeWorkgroupSize - 1) / kProbeWorkgroupSize);
    context.submit("probing the distance estimator", [&](gpu::Commands& commands) {
      commands.dispatch(pipeline, bindings, {groups, 1, 1}, push);
      commands.hostReadBarrier();
    });
    std::memcpy(results.data() + first, output.bytes().data(), count * sizeof(glm::vec4));
  }
  return results;
}

}  // namespace fracaleido::render
