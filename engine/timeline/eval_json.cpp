// `fracaleido eval`: the values of a timeline at one time as JSON that mirrors the timeline:
// the same section and key names, every default resolved, plain numbers in the units the
// timeline is written in (degrees, sRGB-encoded colours, unit directions, seconds).
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/json_text.h"
#include "timeline/enum_names.h"
#include "timeline/text.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

std::string number(float v) { return detail::formatNumber(v + 0.0f); }  // + 0: never "-0"
std::string number(double v) { return detail::formatNumber(v + 0.0); }
std::string number(int v) { return std::to_string(v); }
std::string vector(glm::vec3 v) { return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]"; }
std::string boolean(bool v) { return v ? "true" : "false"; }

std::string string(std::string_view text) { return jsonString(text); }

// {"a": 1, "b": [1, 2, 3]}: the entries in the order given.
using Entries = std::vector<std::pair<std::string, std::string>>;
std::string object(const Entries& entries) {
  std::string out = "{";
  for (size_t i = 0; i < entries.size(); ++i)
    out += (i ? ", " : "") + string(entries[i].first) + ": " + entries[i].second;
  return out + "}";
}

// {"sphere_fold": {"min_radius2": 0.25, "fixed_radius2": 1}}: the parameters in the
// descriptor's order, then the iteration range where the operator has one.
std::string operatorJson(const fractal::Operator& op) {
  Entries params;
  for (size_t i = 0; i < op.descriptor->params.size(); ++i) {
    const fractal::ParamSpec& spec = op.descriptor->params[i];
    const bool isNumber = spec.kind == fractal::ParamKind::Number || spec.kind == fractal::ParamKind::Angle;
    params.emplace_back(std::string(spec.key), isNumber ? number(op.values[i].x) : vector(op.values[i]));
  }
  if (!op.iterations.all())
    params.emplace_back("iterations",
                        "[" + std::to_string(op.iterations.first) + ", " + std::to_string(op.iterations.last) + "]");
  return object({{std::string(op.name()), object(params)}});
}

}  // namespace

std::string evaluatedJson(const Timeline& timeline, double t) {
  // evaluate() first: its checks (and its resolved values: max_distance, unit directions,
  // the operators) are the truth; colours and `up` are printed as written, before decoding.
  const scene::FrameState s = evaluate(timeline, t);
  const int frames = frameCount(timeline);

  const Entries output = {{"resolution", "[" + number(s.resolution.x) + ", " + number(s.resolution.y) + "]"},
                          {"fps", number(timeline.output.fps.value)},
                          {"frames", number(frames)},
                          {"duration", number(frames / timeline.output.fps.value)}};
  const Entries render = {{"max_steps", number(s.march.maxSteps)},
                          {"max_distance", number(s.march.maxDistance)},
                          {"detail", number(s.march.detail)},
                          {"samples", number(s.march.samples)},
                          {"over_relaxation", number(s.march.overRelaxation)},
                          {"shutter", number(s.march.shutter)}};
  std::string operators = "[\n";
  for (size_t i = 0; i < s.fractal.operators.size(); ++i)
    operators += "      " + operatorJson(s.fractal.operators[i]) + (i + 1 < s.fractal.operators.size() ? ",\n" : "\n");
  operators += "    ]";
  const std::string fractal =
      "{\n    \"iterations\": " + number(s.fractal.iterations) + ",\n    \"scale\": " + number(s.fractal.scale) +
      ",\n    \"offset\": " + (s.fractal.offsetIsPosition ? string("position") : vector(s.fractal.offset)) +
      ",\n    \"operators\": " + operators + "\n  }";
  const CameraSettings& c = timeline.camera;
  const Entries camera = {{"position", vector(s.camera.position)},
                          {"look_at", vector(s.camera.lookAt)},
                          {"up", vector(c.up.at(t))},
                          {"fov", number(s.camera.fovDegrees)},
                          {"roll", number(s.camera.rollDegrees)},
                          {"aperture", number(s.camera.aperture)},
                          // Resolved, whichever way the file gives it (auto, a number, a point).
                          {"focus_distance", number(s.camera.focusDistance)}};
  // `light` for a file that writes one (or none), `lights` for a file that writes the list.
  const auto lightJson = [&](size_t i) {
    const LightSettings& l = timeline.lights[i];
    const scene::LightState& state = s.lights[i];
    return object({{l.position ? "position" : "direction", vector(l.position ? state.position : state.direction)},
                   {"color", vector(l.color.at(t))},
                   {"intensity", number(state.intensity)},
                   {"shadows",
                    object({{"enabled", boolean(state.shadows)}, {"softness", number(state.shadowSoftnessDegrees)}})}});
  };
  std::string lights;
  for (size_t i = 0; i < timeline.lights.size(); ++i) lights += (i ? ", " : "") + lightJson(i);
  const Entries shading = {{"ambient", number(s.shading.ambient)},
                           {"diffuse", number(s.shading.diffuse)},
                           {"specular", number(s.shading.specular)},
                           {"shininess", number(s.shading.shininess)}};
  const ColoringSettings& co = timeline.coloring;
  Entries coloring = {{"mode", string(detail::coloringModeName(s.coloring.mode))},
                      {"colors", "[" + vector(co.colors[0].at(t)) + ", " + vector(co.colors[1].at(t)) + ", " +
                                     vector(co.colors[2].at(t)) + "]"},
                      {"color", vector(co.color.at(t))},
                      {"point", vector(co.point.at(t))},
                      {"plane", object({{"normal", vector(s.coloring.traps.planeNormal)},
                                        {"distance", number(co.planeDistance.at(t))}})},
                      {"palette", object({{"a", vector(co.paletteA.at(t))},
                                          {"b", vector(co.paletteB.at(t))},
                                          {"c", vector(co.paletteC.at(t))},
                                          {"d", vector(co.paletteD.at(t))}})},
                      {"palette_frequency", number(co.paletteFrequency.at(t))},
                      {"palette_offset", number(co.paletteOffset.at(t))}};
  if (!co.gradient.empty()) {  // only when written, so that files without one print as before
    std::string stops = "[";
    for (size_t i = 0; i < co.gradient.size(); ++i)
      stops += (i ? ", " : "") + object({{"at", number(co.gradient[i].at)}, {"color", vector(co.gradient[i].color)}});
    coloring.push_back({"gradient", stops + "]"});
  }
  const AoSettings& ao = timeline.ao;
  const Entries aoEntries = {{"enabled", boolean(ao.enabled.at(t))},
                             {"mode", string(detail::aoModeName(ao.mode.at(t)))},
                             {"radius", number(ao.radius.at(t))},
                             {"directions", number(ao.directions.at(t))},
                             {"steps", number(ao.steps.at(t))},
                             {"strength", number(ao.strength.at(t))},
                             {"angle_bias", number(ao.angleBiasDegrees.at(t))},
                             {"blur_radius", number(ao.blurRadius.at(t))},
                             {"blur_sharpness", number(ao.blurSharpness.at(t))}};
  const std::string background =
      timeline.backgroundBottom
          ? object({{"top", vector(timeline.background.at(t))}, {"bottom", vector(timeline.backgroundBottom->at(t))}})
          : vector(timeline.background.at(t));
  const Entries fog = {{"enabled", boolean(timeline.fog.enabled.at(t))},
                       {"density", number(timeline.fog.density.at(t))}};
  const Entries sky = {{"enabled", boolean(timeline.sky.enabled.at(t))},
                       {"top", vector(timeline.sky.top.at(t))},
                       {"bottom", vector(timeline.sky.bottom.at(t))},
                       {"intensity", number(timeline.sky.intensity.at(t))}};
  const Entries glow = {{"enabled", boolean(timeline.glow.enabled.at(t))},
                        {"color", vector(timeline.glow.color.at(t))},
                        {"strength", number(timeline.glow.strength.at(t))},
                        {"falloff", number(timeline.glow.falloff.at(t))}};
  const ColorManagementSettings& cm = timeline.colorManagement;
  Entries colorManagement = {
      {"config", string(cm.config.value)}, {"display", string(cm.display.value)}, {"view", string(cm.view.value)}};
  if (!cm.look.defaulted) colorManagement.push_back({"look", string(cm.look.value)});  // only when written
  colorManagement.push_back({"exposure", number(cm.exposure.at(t))});

  std::string out = "{\n";
  out += "  \"time\": " + number(t) + ",\n";
  out += "  \"frame\": " + number(s.frame) + ",\n";
  out += "  \"output\": " + object(output) + ",\n";
  out += "  \"render\": " + object(render) + ",\n";
  out += "  \"fractal\": " + fractal + ",\n";
  out += "  \"camera\": " + object(camera) + ",\n";
  out += timeline.lightsWritten ? "  \"lights\": [" + lights + "],\n" : "  \"light\": " + lightJson(0) + ",\n";
  out += "  \"shading\": " + object(shading) + ",\n";
  out += "  \"coloring\": " + object(coloring) + ",\n";
  out += "  \"ao\": " + object(aoEntries) + ",\n";
  out += "  \"background\": " + background + ",\n";
  out += "  \"fog\": " + object(fog) + ",\n";
  out += "  \"color_management\": " + object(colorManagement) + ",\n";
  out += "  \"sky\": " + object(sky) + ",\n";
  out += "  \"glow\": " + object(glow) + "\n";
  return out + "}\n";
}

}  // namespace fracaleido::timeline
