#pragma once
// Floating-point operations of the distance estimator, counted from the code: each operator's
// OperatorDescriptor::flops, written from shaders/fractal/*.glsl and held to the compiled
// SPIR-V by tests/bench (so an edited operator cannot silently leave its count behind). An FMA
// counts 2, a dot product of n components 2n-1, a sqrt 1, a division 1; comparisons,
// min/max/clamp/abs and selects count 0 (the usual FLOP convention).
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "fractal/distance_estimator.h"
#include "fractal/operator.h"

namespace fracaleido::bench {

// Per iteration after the operators: p = p*scale + offset (3 mul, 3 add), dr = dr*|scale| + 1 (2).
constexpr int kFlopsPerIterationStep = 8;
// Per evaluation after the loop: length(p) (3 mul, 2 add, 1 sqrt) / |dr| (1 div).
constexpr int kFlopsPerEvaluationTail = 7;

// FLOPs of one distance estimate on the longest path: per iteration, the operators that apply
// in it (their `iterations` ranges), less what their literal parameters fold away
// (fractal::ParamSpec::foldedFlops), plus the step; then the tail. The classic traps of
// distanceEstimateTrapped are not counted: distanceEstimate() drops them.
double flopsPerDistanceEstimate(const fractal::FractalParams& params);

// Float arithmetic of each function of a SPIR-V module whose debug name starts with `name`
// followed by '(' (glslang names functions "plane_fold(vf3;f1;..."), counted per instruction
// as above; every instruction of the body once, so branch arms add up. -1 if no such function.
int spirvFunctionFlops(std::span<const uint32_t> spirv, std::string_view name);

}  // namespace fracaleido::bench
