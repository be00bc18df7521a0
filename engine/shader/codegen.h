#pragma once
// Shader generation: a pure function from an operator stack to GLSL text. Templates live in
// shaders/ (embedded in the binary); lines of the form
//   //@include "file"        are replaced by that file (with #line directives, so compiler
//                            messages name the template file and line), and
//   //@inject NAME           are replaced by generated code (OPERATOR_FUNCTIONS, OPERATOR_CALLS).
// Operator *parameters* are not in the text: they live in the uniform block, so animating
// a timeline never regenerates or recompiles a shader.
#include <span>
#include <string>

#include "fractal/operator.h"
#include "shader/pass_bindings.h"
#include "shaders/shared/frame_abi.h"

namespace fracaleido::shader {

struct ShaderSource {
  std::string name;  // the template's file name, e.g. "march.comp"
  std::string text;  // complete GLSL, ready for the compiler
  // What a frame pass's shader binds after the frame block (declared in `text`); empty for
  // the kernels that declare their own buffers (the probe, the benchmark's).
  PassBindings bindings;
};

// Which part of the march a march.comp pipeline makes: the whole march, or (eight rays per
// invocation only) its first part (FRAC_MARCH_FIRST_ROUNDS rounds of turns), which saves the
// rays still going, and the rest parts of those rays' march, one pipeline dispatched once a
// part with the part in its push constant (render::marchesInParts).
enum class MarchPart { Whole, First, Rest };

// What a march.comp pipeline is built for (the choices are compiled in; render chooses them).
struct MarchShaderChoices {
  int raysPerInvocation = 2;  // pixels an invocation marches: 2, 4 or 8 (render::marchRaysFor)
  MarchPart part = MarchPart::Whole;
  // The first part only, the device with subgroup arithmetic: a SIMD row ends its first part
  // once few of its rays still go (march.comp fewStillGo).
  bool endRowsEarly = false;
  // The device with subgroup arithmetic and ballots: a SIMD row takes its slots on the hit list
  // and the lists of rays going on with one atomic (march.comp reserveHits).
  bool subgroupAppends = false;
  // Whether the misses write their gSurface texels: only the steps AOV reads a miss's (its
  // steps); without, an unwritten texel reads as a miss all the same (gbuffer.glsl).
  bool stepsAov = true;
  // Whether each ray keeps the smallest DE it sees in gGlow (the frame has glow).
  bool glow = false;
};

// The march pass: G-buffer (hit distance, depth, steps) and the hit list for one tile.
ShaderSource generateMarchShader(fractal::OperatorStackView stack, const MarchShaderChoices& choices = {});
// The surface pass after it: normals, trap values and DE-based AO at the march's hits, the
// normals' DE taps in `chains` (2, 4 or 8; render::surfaceChainsFor) dependency chains.
// `coloringFlag` (FRAC_COLORING_*) and `deAo` (ao.mode de, enabled) are compiled in: neither
// is animatable, and lavapipe ran the other colourings' and the DE AO's arms under a zero mask
// in every SIMD row.
ShaderSource generateSurfaceShader(fractal::OperatorStackView stack, int chains = 2,
                                   int coloringFlag = FRAC_COLORING_ORBIT_TRAP, bool deAo = false);
// The shadow pass after that: each hit's shadows towards the lights with shadows, the rays of
// `raysPerInvocation` (2 or 4; render::shadowRaysFor) hits an invocation marched together.
ShaderSource generateShadowShader(fractal::OperatorStackView stack, int raysPerInvocation = 2);
// The cone pass before it: where each block of pixels may start marching (march_cone.comp);
// with `stepsAov`, the pixels that it keeps off the march get their share of its steps. Each
// invocation marches `chains` (2 or 8; render::coneChainsFor) cones as that many DE chains.
// With `glow`, a cone hands over where the DE falls within the glow's reach.
ShaderSource generateMarchConeShader(fractal::OperatorStackView stack, bool stepsAov = true, int chains = 2,
                                     bool glow = false);
// The shade pass: Phong over the G-buffer, into the colour output and, with `aovOutputs`, the
// AOV images of core/aovs.h (shadeBindings).
ShaderSource generateShadeShader(bool aovOutputs = true);
// HBAO over the G-buffer, and one axis of its blur.
ShaderSource generateHbaoShader();
ShaderSource generateAoBlurShader();
// A test/diagnostic kernel: the distance estimator and orbit-trap weights at given points.
ShaderSource generateDistanceProbeShader(fractal::OperatorStackView stack);

// de_grid.comp for the stack: the DE at voxel-block corners or points (mesh export).
ShaderSource generateDistanceGridShader(fractal::OperatorStackView stack);

// A benchmark kernel (tools/bench/harness/de_ceiling.h): the march's DE in chains of
// `raysPerInvocation` (2, 4 or 8) with no march logic around it.
ShaderSource generateDeThroughputShader(fractal::OperatorStackView stack, int raysPerInvocation);

// Any template from shaders/ with includes resolved and the given injections applied
// (exposed for tests). Unknown includes or injections are InternalErrors.
struct Injection {
  std::string name;
  std::string code;
};
ShaderSource expandTemplate(const std::string& templateName, std::span<const Injection> injections);

// The distance estimator and the orbit trap in several dependency chains (DISTANCE_CHAINS in
// distance.glsl): distanceEstimatePair / Quad / Oct (2, 4, 8 points; Oct returns the first four
// DEs and the last four in `second`) and orbitTrapWeightsPair / Quad, each a loop of the one
// step function (distanceEstimateStep, orbitTrapStep) per point.
std::string distanceChains();

// The generated call sequence for a stack: "plane_fold(p, dr, u.operatorData[0], ...);" per operator.
std::string operatorCalls(fractal::OperatorStackView stack);

}  // namespace fracaleido::shader
