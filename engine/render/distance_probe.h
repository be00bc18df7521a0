#pragma once
// The GPU's fractal functions at given points: the diagnostic kernel tests hold against the
// CPU twins in engine/fractal (distance estimator, orbit traps, DE-based AO, palette), so the
// GLSL and C++ never drift. Compiles the probe shader for the stack on every call; meant for
// tests and diagnostics, not frames.
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "fractal/distance_estimator.h"
#include "gpu/context.h"
#include "scene/frame_state.h"
#include "shader/compiler.h"

namespace fracaleido::render {

struct ProbeInput {
  glm::vec3 point{0};
  glm::vec3 normal{0, 0, 1};  // DE-based AO: the unit surface normal at `point`
  float slope = 1;            // DE-based AO: the DE's gradient length there (fractal::gradientLength)
  float paletteT = 0;         // the palette's argument
};

struct ProbeResult {
  float distance = 0;            // fractal::DistanceEstimator
  glm::vec3 orbitWeights{0};     // DistanceEstimator::orbitTrapWeights
  fractal::TrapDistances traps;  // DistanceEstimator::trapDistances
  float deAo = 1;                // fractal::deAmbientOcclusion
  glm::vec3 palette{0};          // fractal::paletteColor(frame.coloring.palette, paletteT)
};

// Uses frame.fractal, frame.coloring (trap shapes, palette) and frame.ao (radius, strength;
// steps = the DE-based AO's samples). One result per input, in order.
std::vector<ProbeResult> probeShading(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                      const scene::FrameState& frame, std::span<const ProbeInput> inputs);

// The distance estimate and orbit-trap weights only: x = DE, yzw = weights.
std::vector<glm::vec4> probeDistance(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                     const fractal::FractalParams& params, std::span<const glm::vec3> points);

}  // namespace fracaleido::render
