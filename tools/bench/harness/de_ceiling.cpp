#include "de_ceiling.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "core/errors.h"
#include "flop_table.h"
#include "render/uniforms.h"
#include "scene/frame_state.h"
#include "shader/codegen.h"
#include "timed_dispatch.h"

namespace fracaleido::bench {
namespace {

constexpr uint32_t kLocalSize = FRAC_LIST_WORKGROUP;  // de_throughput.comp's local_size_x
constexpr uint32_t kWorkGroups = 1024;  // 65536 invocations, as the FMA peak's

// de_throughput.comp's startDirection, in the same float operations.
glm::vec3 startDirection(uint32_t invocation, int rays, int k) {
  const float i = static_cast<float>(invocation * static_cast<uint32_t>(rays) + static_cast<uint32_t>(k)) + 0.5f;
  const float ring = i * 0.000244140625f;
  const float z = 1.0f - 2.0f * (ring - std::floor(ring));
  const float phi = 2.39996323f * i;
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// The sink's vec4s per invocation: the rays' last DEs, four to a vec4 (two rays: x, y).
size_t sinkVectors(int rays) { return rays > 4 ? 2 : 1; }

// The kernel for `params` with its uniforms and sink, ready to dispatch.
struct DeThroughputKernel {
  DeThroughputKernel(gpu::Context& context, const shader::ShaderCompiler& compiler,
                     const fractal::FractalParams& params, int rays, uint32_t invocations)
      : pipeline(context.createPipeline(
            {"de_throughput.comp",
             compiler.compile(shader::generateDeThroughputShader(render::operatorStack(params), rays)).spirv,
             {gpu::BindingKind::UniformBuffer, gpu::BindingKind::StorageBuffer},
             static_cast<uint32_t>(sizeof(abi::TilePush))})),
        uniforms(context.createBuffer(sizeof(abi::FrameUniforms), gpu::BufferUsage::Uniform)),
        sink(context.createBuffer(size_t{invocations} * sinkVectors(rays) * sizeof(glm::vec4),
                                  gpu::BufferUsage::Storage)),
        bindings(makeBindings(context)),
        radius(deThroughputStartRadius(params)) {
    scene::FrameState frame;  // the same packing as a frame's
    frame.fractal = params;
    const abi::FrameUniforms u = render::packFrameUniforms(frame);
    std::memcpy(uniforms.bytes().data(), &u, sizeof u);
  }

  gpu::BindGroup makeBindings(gpu::Context& context) {
    const gpu::Resource resources[] = {&uniforms, &sink};
    return context.createBindGroup(pipeline, resources);
  }

  abi::TilePush push(int steps) const { return {{steps, std::bit_cast<int32_t>(radius), 0, 0}}; }

  gpu::Pipeline pipeline;
  gpu::Buffer uniforms, sink;
  gpu::BindGroup bindings;
  float radius;
};

}  // namespace

float deThroughputStartRadius(const fractal::FractalParams& params) {
  const float bound = fractal::boundingRadius(params, 0.0f);
  return bound > 0.0f ? bound : 4.0f;
}

DeCeiling measureDeCeiling(gpu::Context& context, const shader::ShaderCompiler& compiler,
                           const fractal::FractalParams& params, int rays, double minSeconds, int rounds) {
  if (!context.supportsTimestamps()) throw Failure("measuring the DE ceiling: the device has no GPU timestamps");
  const uint32_t invocations = kLocalSize * kWorkGroups;
  DeThroughputKernel kernel(context, compiler, params, rays, invocations);
  gpu::TimestampPool pool = context.createTimestampPool(2);
  const auto timed = [&](int steps) {
    return timedDispatchSeconds(context, pool, "the DE ceiling shader", [&](gpu::Commands& commands) {
      commands.dispatch(kernel.pipeline, kernel.bindings, gpu::WorkGroups{kWorkGroups, 1, 1}, kernel.push(steps));
    });
  };
  const GrownTiming timing = growUntilLongEnough(timed, 1, 1 << 20, minSeconds, rounds);
  DeCeiling best;
  best.rays = rays;
  best.evaluations = double{invocations} * rays * timing.count;
  best.flopsPerDe = flopsPerDistanceEstimate(params);
  best.seconds = timing.seconds;
  return best;
}

std::vector<float> runDeThroughput(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                   const fractal::FractalParams& params, int rays, int steps, uint32_t invocations) {
  if (steps < 1) throw InternalError("runDeThroughput: " + std::to_string(steps) + " steps (at least 1)");
  const uint32_t groups = (invocations + kLocalSize - 1) / kLocalSize;
  DeThroughputKernel kernel(context, compiler, params, rays, groups * kLocalSize);
  context.submit("the DE ceiling shader", [&](gpu::Commands& commands) {
    commands.dispatch(kernel.pipeline, kernel.bindings, gpu::WorkGroups{groups, 1, 1}, kernel.push(steps));
    commands.hostReadBarrier();
  });
  const auto* sink = reinterpret_cast<const float*>(kernel.sink.bytes().data());
  const size_t stride = 4 * sinkVectors(rays);
  std::vector<float> last;
  for (size_t i = 0; i < invocations; ++i)
    for (size_t k = 0; k < static_cast<size_t>(rays); ++k) last.push_back(sink[i * stride + k]);
  return last;
}

std::vector<float> deThroughputCpu(const fractal::FractalParams& params, int rays, int steps, uint32_t invocation) {
  const fractal::DistanceEstimator de(params);
  const float radius = deThroughputStartRadius(params);
  std::vector<float> last(static_cast<size_t>(rays), 0.0f);
  for (size_t k = 0; k < last.size(); ++k) {
    const glm::vec3 dir = startDirection(invocation, rays, static_cast<int>(k));
    float t = 0.0f;
    for (int step = 0; step < steps; ++step) {
      last[k] = de(dir * (radius - t));
      t += last[k];
    }
  }
  return last;
}

}  // namespace fracaleido::bench
