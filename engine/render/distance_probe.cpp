#include "render/distance_probe.h"

#include <algorithm>
#include <cstring>

#include "core/errors.h"
#include "render/uniforms.h"
#include "shader/codegen.h"

namespace fracaleido::render {
namespace {
constexpr uint32_t kProbeWorkgroupSize = FRAC_LIST_WORKGROUP;  // distance_probe.comp's local_size_x
constexpr size_t kInputVec4s = 2, kResultVec4s = 3;  // per point (distance_probe.comp)
}  // namespace

std::vector<ProbeResult> probeShading(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                      const scene::FrameState& frame, std::span<const ProbeInput> inputs) {
  if (inputs.empty()) return {};
  // The DE's loop runs at least once (shaders/distance.glsl), as the timeline asks.
  if (frame.fractal.iterations < 1)
    throw InternalError("probeShading: " + std::to_string(frame.fractal.iterations) +
                        " fractal iterations (at least 1)");
  const shader::CompiledShader compiled =
      compiler.compile(shader::generateDistanceProbeShader(operatorStack(frame.fractal)));
  const gpu::Pipeline pipeline = context.createPipeline(
      {"distance_probe.comp",
       compiled.spirv,
       {gpu::BindingKind::UniformBuffer, gpu::BindingKind::StorageBuffer, gpu::BindingKind::StorageBuffer},
       sizeof(abi::TilePush)});

  // The same packing as a frame.
  const abi::FrameUniforms u = packFrameUniforms(frame);
  gpu::Buffer uniforms = context.createBuffer(sizeof u, gpu::BufferUsage::Uniform);
  std::memcpy(uniforms.bytes().data(), &u, sizeof u);

  // Chunks that respect the workgroup-count and storage-buffer limits (128 MiB on lavapipe).
  const gpu::DeviceLimits& limits = context.limits();
  const size_t chunk =
      std::min({inputs.size(), size_t{limits.maxWorkGroupCount[0]} * kProbeWorkgroupSize,
                static_cast<size_t>(limits.maxStorageBufferBytes / (kResultVec4s * sizeof(glm::vec4)))});
  gpu::Buffer input = context.createBuffer(chunk * kInputVec4s * sizeof(glm::vec4), gpu::BufferUsage::Storage);
  gpu::Buffer output = context.createBuffer(chunk * kResultVec4s * sizeof(glm::vec4), gpu::BufferUsage::Storage);
  const gpu::Resource resources[] = {&uniforms, &input, &output};
  const gpu::BindGroup bindings = context.createBindGroup(pipeline, resources);

  std::vector<ProbeResult> results;
  results.reserve(inputs.size());
  for (size_t first = 0; first < inputs.size(); first += chunk) {
    const size_t count = std::min(chunk, inputs.size() - first);
    auto* in = reinterpret_cast<glm::vec4*>(input.bytes().data());
    for (size_t i = 0; i < count; ++i) {
      const ProbeInput& p = inputs[first + i];
      in[kInputVec4s * i] = glm::vec4(p.point, p.paletteT);
      in[kInputVec4s * i + 1] = glm::vec4(p.normal, p.slope);
    }
    const abi::TilePush push{{static_cast<int>(count), 0, 0, 0}};
    const auto groups = static_cast<uint32_t>((count + kProbeWorkgroupSize - 1) / kProbeWorkgroupSize);
    context.submit("probing the distance estimator", [&](gpu::Commands& commands) {
      commands.dispatch(pipeline, bindings, {groups, 1, 1}, push);
      commands.hostReadBarrier();
    });
    const auto* out = reinterpret_cast<const glm::vec4*>(output.bytes().data());
    for (size_t i = 0; i < count; ++i) {
      const glm::vec4 distance = out[kResultVec4s * i], traps = out[kResultVec4s * i + 1],
                      palette = out[kResultVec4s * i + 2];
      results.push_back({distance.x,
                         {distance.y, distance.z, distance.w},
                         {traps.x, traps.y, traps.z},
                         traps.w,
                         {palette.x, palette.y, palette.z}});
    }
  }
  return results;
}

std::vector<glm::vec4> probeDistance(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                     const fractal::FractalParams& params, std::span<const glm::vec3> points) {
  scene::FrameState frame;
  frame.fractal = params;
  frame.ao.radius = 0;  // skips the DE-based AO: these callers do not want it, and it costs 7 DEs a point
  std::vector<ProbeInput> inputs;
  inputs.reserve(points.size());
  for (const glm::vec3& p : points) inputs.push_back({.point = p});
  std::vector<glm::vec4> out;
  out.reserve(points.size());
  for (const ProbeResult& r : probeShading(context, compiler, frame, inputs))
    out.emplace_back(r.distance, r.orbitWeights);
  return out;
}

}  // namespace fracaleido::render
