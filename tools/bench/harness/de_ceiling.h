#pragma once
// The ceiling of the march kernel's FLOP rate on a device: the scene's own distance estimator
// through the march's chains of 2, 4 or 8 (distanceEstimatePair / Quad / Oct), with every SIMD lane
// busy and nothing else in the loop (shaders/de_throughput.comp: each invocation sphere-traces
// its rays toward the fractal and never stops). What the march does beyond it (the hit test,
// the over-relaxation's fallback, the end of the march, lanes waiting for the longest ray of
// their row, normals and stores) is the gap between this and the march's own rate.
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "fractal/distance_estimator.h"
#include "gpu/context.h"
#include "shader/compiler.h"

namespace fracaleido::bench {

struct DeCeiling {
  int rays = 0;            // DE chains per invocation (2, 4 or 8)
  double evaluations = 0;  // DE evaluations of one timed dispatch
  double seconds = 0;      // its device time, the fastest of the rounds
  double flopsPerDe = 0;   // flop_table.h, longest path
  double deRate() const { return seconds > 0 ? evaluations / seconds : 0; }
  double flopRate() const { return deRate() * flopsPerDe; }
};

// Grows the steps per ray until one dispatch takes >= minSeconds of device time, then keeps
// the fastest of `rounds`. Failure if the device has no timestamps.
DeCeiling measureDeCeiling(gpu::Context& context, const shader::ShaderCompiler& compiler,
                           const fractal::FractalParams& params, int rays, double minSeconds = 0.2, int rounds = 3);

// The kernel's output for `invocations` invocations after `steps` steps: the rays' last DEs,
// invocation after invocation (`rays` each). For tests, against deThroughputCpu.
std::vector<float> runDeThroughput(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                   const fractal::FractalParams& params, int rays, int steps, uint32_t invocations);

// The same on the CPU (fractal::DistanceEstimator), for one invocation: its `rays` last DEs.
std::vector<float> deThroughputCpu(const fractal::FractalParams& params, int rays, int steps, uint32_t invocation);

// Where the kernel's rays start: the fractal's bounding sphere (fractal::boundingRadius), or
// radius 4 where it has none.
float deThroughputStartRadius(const fractal::FractalParams& params);

}  // namespace fracaleido::bench
