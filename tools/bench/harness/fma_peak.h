#pragma once
// The device's measured floating-point peak: a compute shader that does nothing but
// independent FMA chains (8 vec4 chains per invocation, so neither latency nor memory
// limits it), timed by GPU timestamps. The march kernel's FLOP rate is reported as a share
// of this number, measured on the same device in the same run.
#include "gpu/context.h"
#include "shader/compiler.h"

namespace fracaleido::bench {

struct PeakResult {
  double flopsPerSecond = 0;  // best of the timed dispatches
  double flops = 0;           // of one dispatch
  double seconds = 0;         // device time of that dispatch
};

// Grows the loop count until one dispatch takes >= minSeconds of device time, then keeps the
// fastest of `rounds` dispatches. Failure if the device has no timestamps.
PeakResult measureFmaPeak(gpu::Context& context, const shader::ShaderCompiler& compiler, double minSeconds = 0.2,
                          int rounds = 3);

}  // namespace fracaleido::bench
