#pragma once
// The GPU distance estimator at given points: the diagnostic kernel tests hold against the
// CPU reference (fractal::DistanceEstimator), so the GLSL and C++ operators never drift.
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "fractal/distance_estimator.h"
#include "gpu/context.h"
#include "shader/compiler.h"

namespace fracaleido::render {

// One result per point: x = distance estimate, yzw = orbit-trap weights there (the same
// functions as the march pass, from shaders/distance.glsl). Compiles the probe shader for
// the params' operator stack on every call; meant for tests and diagnostics, not frames.
std::vector<glm::vec4> probeDistance(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                     const fractal::FractalParams& params, std::span<const glm::vec3> points);

}  // namespace fracaleido::render
