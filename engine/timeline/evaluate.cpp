// Timeline -> FrameState at a time: every Param asked for its value at t, defaults already
// resolved by the parser, colours decoded, directions normalised, per-time checks made.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include <glm/geometric.hpp>

#include "core/color_math.h"
#include "timeline/text.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {

using detail::formatNumber;
using detail::formatSeconds;
using detail::formatVector;

// `auto` max distance: the original program's rule.
constexpr float kAutoMaxDistanceMargin = 25.0f;

// Below this length a view direction or a cross product counts as zero: the camera basis
// (scene/camera.cpp) would normalise a vector of (almost) no length into NaN.
constexpr double kDegenerateLength = 1e-6;

int frameCount(const Timeline& timeline) {
  if (timeline.output.frames) return timeline.output.frames->value;
  // The parser checked that this is 1..kMaxFrames.
  return static_cast<int>(std::lround(timeline.output.durationSeconds.value * timeline.output.fps.value));
}

double frameTime(const Timeline& timeline, int frame) { return frame / timeline.output.fps.value; }

// The parameters the shader may take as literals (fractal::ParamSpec::packedAt): those the
// timeline leaves at their defaults, which are then constant.
static uint32_t literalParams(const OperatorItem& item) {
  uint32_t bits = 0;
  for (size_t i = 0; i < item.params.size(); ++i) {
    const bool defaulted = std::visit([](const auto& p) { return p.defaulted; }, item.params[i]);
    if (item.descriptor->params[i].packedAt >= 0 && defaulted) bits |= 1u << i;
  }
  return bits;
}

fractal::OperatorStack operatorStack(const Timeline& timeline) {
  fractal::OperatorStack stack;
  for (const OperatorItem& item : timeline.fractal.operators)
    stack.push_back({item.descriptor, !item.iterations.all(), literalParams(item)});
  return stack;
}

template <class T>
static const Param<T>& operatorParam(const OperatorItem& item, std::string_view key) {
  const int index = fractal::paramIndex(*item.descriptor, key);
  const Param<T>* param = index < 0 ? nullptr : std::get_if<Param<T>>(&item.params[static_cast<size_t>(index)]);
  if (!param)
    throw InternalError(std::string(item.descriptor->name) + " has no parameter '" + std::string(key) +
                        "' of that type");
  return *param;
}

const Param<float>& OperatorItem::number(std::string_view key) const { return operatorParam<float>(*this, key); }
const Param<glm::vec3>& OperatorItem::vector(std::string_view key) const {
  return operatorParam<glm::vec3>(*this, key);
}

// The frame showing time t. The 1e-9 keeps frameTime(f) in frame f despite rounding
// (frame 3 at 30 fps is 0.1 s, and 0.1 * 30 is 2.9999999999999996).
bool isPastTheLastFrame(const Timeline& timeline, double timeSeconds) {
  return std::floor(timeSeconds * timeline.output.fps.value + 1e-9) > frameCount(timeline) - 1;
}

static int frameAt(const Timeline& timeline, double t) {
  const double frame = std::floor(t * timeline.output.fps.value + 1e-9);
  const int last = frameCount(timeline) - 1;
  if (!(frame >= 0)) return 0;  // also NaN
  return frame >= last ? last : static_cast<int>(frame);
}

static glm::vec3 unit(glm::vec3 v) { return glm::vec3(glm::normalize(glm::dvec3(v))); }

// With tracks a parameter and its atMost bound can cross at some times only; the parser checks
// constant ones.
static void checkAtMostAt(const OperatorItem& item, const fractal::Operator& op, size_t index, double t) {
  for (const fractal::ParamSpec& spec : item.descriptor->params) {
    if (spec.atMost.empty()) continue;
    const float low = op.number(spec.key), high = op.number(spec.atMost);
    if (low <= high) continue;
    const std::string path = "fractal.operators[" + std::to_string(index) + "]." + std::string(item.descriptor->name) +
                             "." + std::string(spec.key);
    throw InputError(item.number(spec.key).loc, path,
                     "must be at most " + std::string(spec.atMost) + " (" + formatNumber(high) + "), got " +
                         formatNumber(low) + " at " + formatSeconds(t));
  }
}

static fractal::Operator evaluateOperator(const OperatorItem& item, size_t index, double t) {
  fractal::Operator op{item.descriptor, {}, item.iterations, literalParams(item)};
  for (size_t i = 0; i < item.params.size(); ++i) {
    const fractal::ParamKind kind = item.descriptor->params[i].kind;
    op.values[i] = std::visit(
        [&](const auto& p) -> glm::vec3 {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, Param<float>>)
            return glm::vec3(p.at(t), 0, 0);
          else
            return kind == fractal::ParamKind::Direction ? unit(p.at(t)) : p.at(t);
        },
        item.params[i]);
  }
  checkAtMostAt(item, op, index, t);
  return op;
}

static fractal::FractalParams evaluateFractal(const FractalSettings& f, double t) {
  fractal::FractalParams params;
  params.iterations = f.iterations.at(t);
  params.scale = f.scale.at(t);
  params.offsetIsPosition = f.offsetIsPosition;
  params.offset = f.offset.at(t);
  for (size_t i = 0; i < f.operators.size(); ++i) params.operators.push_back(evaluateOperator(f.operators[i], i, t));
  return params;
}

// The camera checks that need evaluated values: with tracks, position and look_at can meet
// (or up line up with the view) at one time only.
static scene::CameraState evaluateCamera(const CameraSettings& c, double t) {
  scene::CameraState camera;
  camera.position = c.position.at(t);
  camera.lookAt = c.lookAt.at(t);
  const bool moving = c.position.animated() || c.lookAt.animated() || c.up.animated();
  const std::string when = moving ? " at " + formatSeconds(t) : "";
  const glm::dvec3 view = glm::dvec3(camera.lookAt) - glm::dvec3(camera.position);
  if (glm::length(view) < kDegenerateLength)
    throw InputError(c.position.loc, "camera.position",
                     "must differ from camera.look_at, both are " + formatVector(camera.position) + when);
  const glm::dvec3 up = glm::dvec3(c.up.at(t));
  const glm::dvec3 forward = glm::normalize(view), upUnit = glm::normalize(up);
  if (glm::length(glm::cross(forward, upUnit)) < kDegenerateLength)
    throw InputError(c.up.loc, "camera.up",
                     "must not be parallel to the view direction " + formatVector(glm::vec3(forward)) +
                         " (from position to look_at), got " + formatVector(c.up.at(t)) +
                         (c.up.defaulted ? " (the default)" : "") + when);
  camera.up = glm::vec3(upUnit);
  camera.fovDegrees = c.fovDegrees.at(t);
  camera.rollDegrees = c.rollDegrees.at(t);
  camera.aperture = c.aperture.at(t);
  if (c.focusPoint) {
    // The focus plane passes through the point: its depth along the view axis.
    const glm::vec3 point = c.focusPoint->at(t);
    const double depth = glm::dot(glm::dvec3(point) - glm::dvec3(camera.position), forward);
    if (!(depth > kDegenerateLength))
      throw InputError(c.focusPoint->loc, "camera.focus.point",
                       formatVector(point) + " is not ahead of the camera (depth " +
                           formatNumber(static_cast<float>(depth)) + " along the view axis)" +
                           (moving || c.focusPoint->animated() ? " at " + formatSeconds(t) : ""));
    camera.focusDistance = static_cast<float>(depth);
  } else {
    camera.focusDistance = c.focusDistance ? c.focusDistance->at(t) : static_cast<float>(glm::length(view));
  }
  return camera;
}

scene::FrameState evaluate(const Timeline& timeline, double t) {
  scene::FrameState s;
  s.timeSeconds = t;
  s.frame = frameAt(timeline, t);
  s.resolution = timeline.output.resolution.value;
  s.fractal = evaluateFractal(timeline.fractal, t);
  s.camera = evaluateCamera(timeline.camera, t);

  const RenderSettings& r = timeline.render;
  s.march.maxSteps = r.maxSteps.at(t);
  s.march.maxDistance = r.maxDistance ? r.maxDistance->at(t) : glm::length(s.camera.position) + kAutoMaxDistanceMargin;
  s.march.detail = r.detail.at(t);
  s.march.samples = r.samples.at(t);
  s.march.overRelaxation = r.overRelaxation.at(t);
  s.march.shutter = r.shutter.at(t);

  s.lights.clear();
  for (const LightSettings& l : timeline.lights) {
    scene::LightState& light = s.lights.emplace_back();
    light.direction = unit(l.direction.at(t));
    light.color = srgbToLinear(l.color.at(t));
    light.intensity = l.intensity.at(t);
    light.point = l.position.has_value();
    if (l.position) light.position = l.position->at(t);
    light.shadows = l.shadows.at(t);
    light.shadowSoftnessDegrees = l.shadowSoftness.at(t);
  }

  const ShadingSettings& sh = timeline.shading;
  s.shading = {sh.ambient.at(t), sh.diffuse.at(t), sh.specular.at(t), sh.shininess.at(t)};

  const ColoringSettings& c = timeline.coloring;
  s.coloring.mode = c.mode.at(t);
  for (size_t i = 0; i < 3; ++i) s.coloring.colors[i] = srgbToLinear(c.colors[i].at(t));
  s.coloring.solid = srgbToLinear(c.color.at(t));
  s.coloring.traps = {c.point.at(t), unit(c.planeNormal.at(t)), c.planeDistance.at(t)};
  s.coloring.palette = {c.paletteA.at(t), c.paletteB.at(t), c.paletteC.at(t), c.paletteD.at(t)};
  for (const ColoringSettings::GradientStop& stop : c.gradient)
    s.coloring.gradient.push_back({stop.at, srgbToLinear(stop.color)});
  s.coloring.paletteFrequency = c.paletteFrequency.at(t);
  s.coloring.paletteOffset = c.paletteOffset.at(t);

  const AoSettings& ao = timeline.ao;
  s.ao.enabled = ao.enabled.at(t);
  s.ao.radius = ao.radius.at(t);
  s.ao.directions = ao.directions.at(t);
  s.ao.steps = ao.steps.at(t);
  s.ao.strength = ao.strength.at(t);
  s.ao.mode = ao.mode.at(t) == AoMode::De ? scene::AoMode::De : scene::AoMode::Hbao;
  s.ao.angleBiasDegrees = ao.angleBiasDegrees.at(t);
  s.ao.blurRadius = ao.blurRadius.at(t);
  s.ao.blurSharpness = ao.blurSharpness.at(t);

  s.background = srgbToLinear(timeline.background.at(t));
  if (timeline.backgroundBottom) s.backgroundBottom = srgbToLinear(timeline.backgroundBottom->at(t));
  s.fog = {timeline.fog.enabled.at(t), timeline.fog.density.at(t)};
  s.sky = {timeline.sky.enabled.at(t), srgbToLinear(timeline.sky.top.at(t)), srgbToLinear(timeline.sky.bottom.at(t)),
           timeline.sky.intensity.at(t)};
  s.glow = {timeline.glow.enabled.at(t), srgbToLinear(timeline.glow.color.at(t)), timeline.glow.strength.at(t),
            timeline.glow.falloff.at(t)};
  s.exposure = timeline.colorManagement.exposure.at(t);
  return s;
}

double shutterTime(const Timeline& timeline, double timeSeconds, float shutter, double u) {
  return timeSeconds + shutter * (u - 0.5) / timeline.output.fps.value;
}

scene::FrameState evaluateWithSamples(const Timeline& timeline, double timeSeconds) {
  scene::FrameState state = evaluate(timeline, timeSeconds);
  const int samples = state.march.samples;
  if (state.march.shutter > 0)
    for (int k = 0; k < samples; ++k)
      evaluate(timeline, shutterTime(timeline, timeSeconds, state.march.shutter, (k + 0.5) / samples));
  return state;
}

void validateTimeline(const Timeline& timeline) {
  // Every frame, not a sample of them: a track can make a value bad at a single frame. A
  // timeline has at most kMaxFrames frames; a million static frames validate in about 0.2 s
  // (with a shutter, times its samples).
  const int frames = frameCount(timeline);
  for (int frame = 0; frame < frames; ++frame) evaluateWithSamples(timeline, frameTime(timeline, frame));
}

}  // namespace fracaleido::timeline
