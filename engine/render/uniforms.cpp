#include "render/uniforms.h"

#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/errors.h"
#include "scene/camera.h"

namespace fracaleido::render {
namespace {

using abi::FrameUniforms;

// std140 gives every vec4/ivec4 member (and array element) a 16-byte slot in declaration
// order; the C++ struct must put each member at the same offset (shaders/shared/frame_abi.h).
constexpr size_t slot(size_t n) { return 16 * n; }
static_assert(offsetof(FrameUniforms, cameraPosition) == slot(0));
static_assert(offsetof(FrameUniforms, cameraForward) == slot(1));
static_assert(offsetof(FrameUniforms, cameraRight) == slot(2));
static_assert(offsetof(FrameUniforms, cameraUp) == slot(3));
static_assert(offsetof(FrameUniforms, march) == slot(4));
static_assert(offsetof(FrameUniforms, sizes) == slot(5));
static_assert(offsetof(FrameUniforms, fractal) == slot(6));
static_assert(offsetof(FrameUniforms, flags) == slot(7));
static_assert(offsetof(FrameUniforms, lightDirection) == slot(8));
static_assert(offsetof(FrameUniforms, lightColor) == slot(9));
static_assert(offsetof(FrameUniforms, shading) == slot(10));
static_assert(offsetof(FrameUniforms, albedo) == slot(11));
static_assert(offsetof(FrameUniforms, trapColors) == slot(12));
static_assert(offsetof(FrameUniforms, trapPoint) == slot(15));
static_assert(offsetof(FrameUniforms, trapPlane) == slot(16));
static_assert(offsetof(FrameUniforms, paletteA) == slot(17));
static_assert(offsetof(FrameUniforms, paletteB) == slot(18));
static_assert(offsetof(FrameUniforms, paletteC) == slot(19));
static_assert(offsetof(FrameUniforms, paletteD) == slot(20));
static_assert(offsetof(FrameUniforms, ao) == slot(21));
static_assert(offsetof(FrameUniforms, aoCounts) == slot(22));
static_assert(offsetof(FrameUniforms, fog) == slot(23));
static_assert(offsetof(FrameUniforms, skyTop) == slot(24));
static_assert(offsetof(FrameUniforms, glow) == slot(27));
static_assert(offsetof(FrameUniforms, shadowImages) == slot(29));
static_assert(offsetof(FrameUniforms, lensShear) == slot(30));
static_assert(offsetof(FrameUniforms, extension) == slot(31));
static_assert(offsetof(FrameUniforms, operatorData) == slot(24 + FRAC_EXTENSION_SLOTS));
static_assert(sizeof(FrameUniforms::operatorData) == slot(FRAC_MAX_OPERATORS * FRAC_OPERATOR_SLOTS));
static_assert(offsetof(FrameUniforms, operatorIterations) ==
              slot(24 + FRAC_EXTENSION_SLOTS + FRAC_MAX_OPERATORS * FRAC_OPERATOR_SLOTS));
static_assert(sizeof(glm::vec4) == 16 && sizeof(glm::ivec4) == 16);
static_assert(FRAC_OPERATOR_SLOTS == fractal::kOperatorSlots, "fractal::pack and the shader ABI disagree");
static_assert(FRAC_MAX_LIGHTS == scene::kMaxLights, "the lights and the shader ABI disagree");
static_assert(FRAC_GLOW_REACH == scene::kGlowReach, "the glow's reach and the shader ABI disagree");
static_assert(FRAC_MAX_GRADIENT_STOPS == fractal::kMaxGradientStops,
              "the gradient's stops and the shader ABI disagree");
// Vulkan guarantees 16 KiB of uniform block (maxUniformBufferRange); stay within it.
static_assert(sizeof(FrameUniforms) <= 16384);

glm::vec4 vec4(glm::vec3 xyz, float w) { return {xyz, w}; }

// The DE the bounding sphere must keep outside it: the march's largest hit threshold, or, with
// glow, where the glow ends, so that no ray outside the sphere would have glowed.
float boundingThreshold(const scene::FrameState& frame, float maxHitThreshold) {
  return frame.glow.enabled ? std::max(maxHitThreshold, scene::glowReach(frame.glow)) : maxHitThreshold;
}

// What the shadow pass takes for a light's softness (its angular diameter): tan(softness / 2).
float shadowTanHalf(const scene::LightState& light) {
  return static_cast<float>(std::tan(glm::radians(static_cast<double>(light.shadowSoftnessDegrees)) / 2.0));
}

int coloringFlag(scene::ColoringMode mode) {
  switch (mode) {
    case scene::ColoringMode::Solid:
      return FRAC_COLORING_SOLID;
    case scene::ColoringMode::OrbitTrap:
      return FRAC_COLORING_ORBIT_TRAP;
    case scene::ColoringMode::OriginTrap:
      return FRAC_COLORING_ORIGIN_TRAP;
    case scene::ColoringMode::PlaneTrap:
      return FRAC_COLORING_PLANE_TRAP;
    case scene::ColoringMode::PointTrap:
      return FRAC_COLORING_POINT_TRAP;
  }
  throw InternalError("unknown scene::ColoringMode");
}

int aoFlag(const scene::AoState& ao) {
  if (!ao.enabled) return FRAC_AO_OFF;
  return ao.mode == scene::AoMode::De ? FRAC_AO_DE : FRAC_AO_HBAO;
}

}  // namespace

abi::FrameUniforms packFrameUniforms(const scene::FrameState& frame, std::optional<glm::vec2> lensPoint) {
  const auto& operators = frame.fractal.operators;
  if (operators.size() > FRAC_MAX_OPERATORS)
    throw InternalError("the operator stack has " + std::to_string(operators.size()) +
                        " operators; the renderer holds " + std::to_string(FRAC_MAX_OPERATORS) +
                        " (the timeline should have rejected this)");

  const scene::CameraBasis pinhole = scene::cameraBasis(frame.camera, frame.resolution);
  const scene::CameraBasis basis = lensPoint ? scene::throughLens(pinhole, frame.camera, *lensPoint) : pinhole;
  const float maxDistance =
      frame.march.maxDistance > 0 ? frame.march.maxDistance : glm::length(frame.camera.position) + 25.0f;

  FrameUniforms u{};
  const float cone = scene::coneFactor(basis, frame.resolution.y, frame.march.detail);
  u.cameraPosition =
      vec4(basis.position, fractal::boundingRadius(frame.fractal, boundingThreshold(frame, maxDistance * cone)));
  u.cameraForward = vec4(basis.forward, basis.tanHalfFov);
  u.cameraRight = vec4(basis.right, basis.aspect);
  u.cameraUp = vec4(basis.up, 0);
  u.lensShear = vec4(basis.shear, 0);
  const float focalPixels = 0.5f * static_cast<float>(frame.resolution.y) / basis.tanHalfFov;
  u.march = {cone, maxDistance, focalPixels, frame.march.overRelaxation};
  u.sizes = {frame.resolution.x, frame.resolution.y, frame.march.maxSteps, frame.fractal.iterations};
  u.fractal = vec4(frame.fractal.offset, frame.fractal.scale);
  u.flags = {frame.fractal.offsetIsPosition ? 1 : 0, coloringFlag(frame.coloring.mode), aoFlag(frame.ao),
             frame.fog.enabled ? 1 : 0};
  // The block's arrays hold so many and no more; the timeline never makes more (a caller's bug).
  if (frame.lights.empty() || frame.lights.size() > size_t{scene::kMaxLights})
    throw InternalError("packFrameUniforms: " + std::to_string(frame.lights.size()) + " lights (1.." +
                        std::to_string(scene::kMaxLights) + ")");
  if (frame.coloring.gradient.size() > size_t{fractal::kMaxGradientStops})
    throw InternalError("packFrameUniforms: " + std::to_string(frame.coloring.gradient.size()) +
                        " gradient stops (at most " + std::to_string(fractal::kMaxGradientStops) + ")");
  // Light 0 where the seed's shading reads it; every light, with the count, in `lights`.
  const scene::LightState& first = frame.lights[0];
  u.lightDirection = vec4(first.direction, first.intensity);
  u.lightColor = vec4(first.color, static_cast<float>(frame.lights.size()));
  for (size_t k = 0; k < frame.lights.size(); ++k) {
    const scene::LightState& light = frame.lights[k];
    u.lights[2 * k] = light.point ? vec4(light.position, 1) : vec4(light.direction, 0);
    u.lights[2 * k + 1] = vec4(light.color * light.intensity, light.shadows ? shadowTanHalf(light) : -1.0f);
    if (light.shadows) (k < 4 ? u.shadowImages.x : u.shadowImages.y) = 1.0f;
  }
  u.shading = {frame.shading.ambient, frame.shading.diffuse, frame.shading.specular, frame.shading.shininess};
  u.albedo = vec4(frame.coloring.solid, 0);
  for (size_t i = 0; i < 3; ++i) u.trapColors[i] = vec4(frame.coloring.colors[i], 0);
  const scene::ColoringState& coloring = frame.coloring;
  u.trapPoint = vec4(coloring.traps.point, 0);
  u.trapPlane = vec4(coloring.traps.planeNormal, coloring.traps.planeDistance);
  u.paletteA = vec4(coloring.palette.a, coloring.paletteFrequency);
  u.paletteB = vec4(coloring.palette.b, coloring.paletteOffset);
  u.paletteC = vec4(coloring.palette.c, static_cast<float>(coloring.gradient.size()));
  for (size_t k = 0; k < coloring.gradient.size(); ++k)
    u.gradientStops[k] = vec4(coloring.gradient[k].color, coloring.gradient[k].at);
  u.paletteD = vec4(coloring.palette.d, 0);
  const scene::AoState& ao = frame.ao;
  u.ao = {ao.radius, ao.strength, std::sin(glm::radians(ao.angleBiasDegrees)), ao.blurSharpness};
  u.aoCounts = {ao.directions, ao.steps, ao.blurRadius, 0};
  u.fog = {frame.fog.density, 0, 0, 0};
  u.skyTop = vec4(frame.sky.top * frame.sky.intensity, frame.sky.enabled ? 1.0f : 0.0f);
  u.skyBottom = vec4(frame.sky.bottom * frame.sky.intensity, 0);
  u.skyUp = vec4(glm::normalize(frame.camera.up), 0);
  if (frame.glow.enabled) {
    u.glow = vec4(frame.glow.color * frame.glow.strength, frame.glow.falloff);
    u.glowReach = glm::vec4(scene::glowReach(frame.glow), 0, 0, 0);
  }
  for (size_t k = 0; k < operators.size(); ++k) {
    const fractal::PackedOperator packed = fractal::pack(operators[k]);
    for (size_t s = 0; s < packed.size(); ++s) u.operatorData[k * FRAC_OPERATOR_SLOTS + s] = packed[s];
    u.operatorIterations[k] = {operators[k].iterations.first, operators[k].iterations.last, 0, 0};
  }
  return u;
}

fractal::OperatorStack operatorStack(const fractal::FractalParams& params) {
  return fractal::stackOf(params.operators);
}

}  // namespace fracaleido::render
