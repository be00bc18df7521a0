#include "fma_peak.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/errors.h"
#include "timed_dispatch.h"

namespace fracaleido::bench {

namespace {

constexpr uint32_t kLocalSize = 64;
constexpr uint32_t kWorkGroups = 1024;  // 65536 invocations: fills a GPU's SMs; lavapipe's threads
constexpr int kChains = 8;              // independent vec4 chains per invocation (FLOPs per loop: 8 * 4 * 2)

// Each chain x = fma(x, a, b) with a < 1 stays finite for any loop count; the sum is stored
// so the compiler cannot drop the loop.
const char* const kSource = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) writeonly buffer Sink { vec4 sink[]; };
layout(push_constant) uniform Push { float a; float b; int loops; int unused; } push;
void main() {
  vec4 seed = vec4(float(gl_GlobalInvocationID.x) * 1e-7);
  vec4 x0 = seed, x1 = seed + 0.1, x2 = seed + 0.2, x3 = seed + 0.3;
  vec4 x4 = seed + 0.4, x5 = seed + 0.5, x6 = seed + 0.6, x7 = seed + 0.7;
  vec4 a = vec4(push.a), b = vec4(push.b);
  for (int i = 0; i < push.loops; ++i) {
    x0 = fma(x0, a, b); x1 = fma(x1, a, b); x2 = fma(x2, a, b); x3 = fma(x3, a, b);
    x4 = fma(x4, a, b); x5 = fma(x5, a, b); x6 = fma(x6, a, b); x7 = fma(x7, a, b);
  }
  sink[gl_GlobalInvocationID.x] = x0 + x1 + x2 + x3 + x4 + x5 + x6 + x7;
}
)";

struct Push {
  float a = 0.999f;
  float b = 0.001f;
  int32_t loops = 0;
  int32_t unused = 0;
};

}  // namespace

PeakResult measureFmaPeak(gpu::Context& context, const shader::ShaderCompiler& compiler, double minSeconds,
                          int rounds) {
  if (!context.supportsTimestamps()) throw Failure("measuring the FMA peak: the device has no GPU timestamps");
  const shader::CompiledShader shader = compiler.compile({"fma_peak.comp", kSource, {}});
  gpu::Pipeline pipeline = context.createPipeline(
      {"fma_peak.comp", shader.spirv, {gpu::BindingKind::StorageBuffer}, static_cast<uint32_t>(sizeof(Push))});
  const uint32_t invocations = kLocalSize * kWorkGroups;
  gpu::Buffer sink = context.createBuffer(size_t{invocations} * 16, gpu::BufferUsage::Storage);
  const gpu::Resource resources[] = {&sink};
  gpu::BindGroup group = context.createBindGroup(pipeline, resources);
  gpu::TimestampPool pool = context.createTimestampPool(2);

  const auto timed = [&](int loops) {
    Push push;
    push.loops = loops;
    return timedDispatchSeconds(context, pool, "the FMA peak shader", [&](gpu::Commands& commands) {
      commands.dispatch(pipeline, group, gpu::WorkGroups{kWorkGroups, 1, 1}, push);
    });
  };
  const GrownTiming timing = growUntilLongEnough(timed, 16, 1 << 24, minSeconds, rounds);
  PeakResult best;
  best.flops = double{invocations} * timing.count * kChains * 4 * 2;
  best.seconds = timing.seconds;
  best.flopsPerSecond = best.seconds > 0 ? best.flops / best.seconds : 0;
  return best;
}

}  // namespace fracaleido::bench
