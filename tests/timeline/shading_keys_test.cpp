// The shading keys of the shading issue (ao.angle_bias/blur_*, traps and palette, background
// gradient, fog): parsed, located, checked and evaluated into FrameState.
#include <gtest/gtest.h>

#include "timeline/overrides.h"

#include "core/errors.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

const std::string kBase =
    "version: 1\n"
    "fractal:\n"
    "  operators:\n"
    "    - box_fold: {}\n"
    "camera: {position: [0, 0, 4]}\n";

scene::FrameState evaluateText(const std::string& extra, double t = 0) {
  return evaluate(parseTimeline(kBase + extra, "t.yaml"), t);
}

std::string errorOf(const std::string& extra) {
  try {
    parseTimeline(kBase + extra, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ShadingKeys, DefaultsMatchTheRenderersTunedDefaults) {
  const scene::FrameState s = evaluateText("");
  const scene::FrameState defaults;
  EXPECT_EQ(s.ao.mode, scene::AoMode::Hbao);
  EXPECT_EQ(s.ao.angleBiasDegrees, defaults.ao.angleBiasDegrees);
  EXPECT_EQ(s.ao.blurRadius, defaults.ao.blurRadius);
  EXPECT_EQ(s.ao.blurSharpness, defaults.ao.blurSharpness);
  EXPECT_EQ(s.coloring.palette.a, defaults.coloring.palette.a);
  EXPECT_EQ(s.coloring.palette.d, defaults.coloring.palette.d);
  EXPECT_EQ(s.coloring.traps.point, defaults.coloring.traps.point);
  EXPECT_FALSE(s.backgroundBottom.has_value());
  EXPECT_FALSE(s.fog.enabled);
}

TEST(ShadingKeys, AoModeAndHbaoSettingsReachTheFrame) {
  const scene::FrameState s =
      evaluateText("ao: {mode: de, radius: 0, angle_bias: 20, blur_radius: 0, blur_sharpness: 8}\n");
  EXPECT_EQ(s.ao.mode, scene::AoMode::De);
  EXPECT_EQ(s.ao.radius, 0.0f);
  EXPECT_EQ(s.ao.angleBiasDegrees, 20.0f);
  EXPECT_EQ(s.ao.blurRadius, 0);
  EXPECT_EQ(s.ao.blurSharpness, 8.0f);
}

TEST(ShadingKeys, TrapsAndPaletteReachTheFrameAndAnimate) {
  const scene::FrameState s = evaluateText(
      "coloring:\n"
      "  mode: plane_trap\n"
      "  point: [0.5, 0, 0]\n"
      "  plane: {normal: [0, 2, 0], distance: 0.25}\n"
      "  palette: {a: [0.5, 0.5, 0.5], b: [0.5, -0.5, 0.5], c: [1, 1, 2], d: [0, 0.33, 0.67]}\n"
      "  palette_frequency: 2\n"
      "  palette_offset: {keys: [{time: 0, value: 0}, {time: 2, value: 1}]}\n",
      1.0);
  EXPECT_EQ(s.coloring.mode, scene::ColoringMode::PlaneTrap);
  EXPECT_EQ(s.coloring.traps.point, glm::vec3(0.5f, 0, 0));
  EXPECT_EQ(s.coloring.traps.planeNormal, glm::vec3(0, 1, 0)) << "normalised on load";
  EXPECT_EQ(s.coloring.traps.planeDistance, 0.25f);
  EXPECT_EQ(s.coloring.palette.b, glm::vec3(0.5f, -0.5f, 0.5f)) << "coefficients are not colours: not decoded";
  EXPECT_EQ(s.coloring.paletteFrequency, 2.0f);
  EXPECT_FLOAT_EQ(s.coloring.paletteOffset, 0.5f);
}

TEST(ShadingKeys, BackgroundGradientAndFog) {
  const scene::FrameState s =
      evaluateText("background: {top: [0.5, 0.5, 0.5], bottom: [0, 0, 0]}\nfog: {enabled: true, density: 0.3}\n");
  EXPECT_NEAR(s.background.r, 0.21404f, 1e-5f) << "decoded from sRGB";
  ASSERT_TRUE(s.backgroundBottom.has_value());
  EXPECT_EQ(*s.backgroundBottom, glm::vec3(0));
  EXPECT_TRUE(s.fog.enabled);
  EXPECT_FLOAT_EQ(s.fog.density, 0.3f);
  // A plain colour (or a track of one) is still a uniform background.
  EXPECT_FALSE(evaluateText("background: [0.1, 0.2, 0.3]\n").backgroundBottom.has_value());
}

TEST(ShadingKeys, BadValuesNameTheirKey) {
  EXPECT_EQ(errorOf("ao: {angle_bias: 75}\n"), "t.yaml:6:18: error: ao.angle_bias: must be between 0 and 60, got 75");
  EXPECT_EQ(errorOf("ao: {blur_radius: 17}\n"), "t.yaml:6:19: error: ao.blur_radius: must be between 0 and 16, got 17");
  EXPECT_EQ(errorOf("fog: {density: -1}\n"), "t.yaml:6:16: error: fog.density: must be at least 0, got -1");
  EXPECT_EQ(errorOf("fog: {enable: true}\n"), "t.yaml:6:7: error: fog.enable: unknown key (did you mean 'enabled'?)");
  EXPECT_EQ(errorOf("background: {top: [0, 0, 0]}\n"), "t.yaml:6:13: error: background: missing required key 'bottom'");
  EXPECT_EQ(errorOf("coloring: {plane: {normal: [0, 0, 0]}}\n"),
            "t.yaml:6:28: error: coloring.plane.normal: must be a non-zero vector, got [0, 0, 0]");
  EXPECT_EQ(errorOf("sky: {intensity: -0.5}\n"), "t.yaml:6:18: error: sky.intensity: must be at least 0, got -0.5");
  EXPECT_EQ(errorOf("sky: {top: [1.5, 0, 0]}\n"), "t.yaml:6:13: error: sky.top[0]: must be between 0 and 1, got 1.5");
  EXPECT_EQ(errorOf("sky: {bottm: [0, 0, 0]}\n"), "t.yaml:6:7: error: sky.bottm: unknown key (did you mean 'bottom'?)");
}

TEST(ShadingKeys, AGradientsStopsAndItsMistakes) {
  const scene::FrameState s = evaluateText(
      "coloring: {gradient: [{at: 0, color: [0, 0, 0]}, {at: 0.25, color: [0.5, 1, 0]}, "
      "{at: 1, color: [1, 1, 1]}]}\n");
  ASSERT_EQ(s.coloring.gradient.size(), 3u);
  EXPECT_FLOAT_EQ(s.coloring.gradient[1].at, 0.25f);
  EXPECT_NEAR(s.coloring.gradient[1].color.r, 0.21404f, 1e-5f) << "decoded from sRGB";
  EXPECT_TRUE(evaluateText("").coloring.gradient.empty());
  EXPECT_EQ(errorOf("coloring: {gradient: [{at: 0, color: [0, 0, 0]}]}\n"),
            "t.yaml:6:22: error: coloring.gradient: expected 2 to 8 stops, got 1");
  EXPECT_EQ(errorOf("coloring: {gradient: [{at: 0.5, color: [0, 0, 0]}, {at: 0.5, color: [1, 1, 1]}]}\n"),
            "t.yaml:6:57: error: coloring.gradient[1].at: stops must come in increasing order: 0.5 after 0.5");
  EXPECT_EQ(errorOf("coloring: {gradient: [{at: 0, color: [0, 0, 0]}, {at: 1.2, color: [1, 1, 1]}]}\n"),
            "t.yaml:6:55: error: coloring.gradient[1].at: must be between 0 and 1, got 1.2");
  EXPECT_EQ(errorOf("coloring: {gradient: [{at: 0, color: [0, 0, 0]}, {at: 1}]}\n"),
            "t.yaml:6:50: error: coloring.gradient[1]: missing required key 'color'");
  EXPECT_EQ(errorOf("coloring: {gradient: fir}\n"),
            "t.yaml:6:22: error: coloring.gradient: unknown gradient 'fir' (did you mean 'fire'?)");
  EXPECT_EQ(errorOf("coloring: {gradient: lava}\n"),
            "t.yaml:6:22: error: coloring.gradient: unknown gradient 'lava' (the named ones: 'fire', 'ice', 'sunset', "
            "'forest' or 'metal')");
  EXPECT_EQ(errorOf("coloring: {gradient: {at: 0}}\n"),
            "t.yaml:6:22: error: coloring.gradient: expected a gradient's name or a sequence of stops [{at: 0, color: "
            "[r, g, b]}, ...], got a map");
  // A named one is its stops: in order, from 0 to 1.
  for (const char* name : {"fire", "ice", "sunset", "forest", "metal"}) {
    const scene::FrameState named = evaluateText(std::string("coloring: {gradient: ") + name + "}\n");
    ASSERT_GE(named.coloring.gradient.size(), 2u) << name;
    EXPECT_EQ(named.coloring.gradient.front().at, 0.0f) << name;
    EXPECT_EQ(named.coloring.gradient.back().at, 1.0f) << name;
    for (size_t k = 1; k < named.coloring.gradient.size(); ++k)
      EXPECT_GT(named.coloring.gradient[k].at, named.coloring.gradient[k - 1].at) << name;
  }
}

TEST(ShadingKeys, ALightListWithAPointLight) {
  const scene::FrameState s = evaluateText(
      "lights:\n"
      "  - {direction: [0, 0, -2], color: [1, 1, 1], intensity: 0.5}\n"
      "  - {position: [1, 2, 3], color: [0.5, 0.5, 0.5], intensity: 4}\n");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_FALSE(s.lights[0].point);
  EXPECT_EQ(s.lights[0].direction, glm::vec3(0, 0, -1));
  EXPECT_FLOAT_EQ(s.lights[0].intensity, 0.5f);
  EXPECT_TRUE(s.lights[1].point);
  EXPECT_EQ(s.lights[1].position, glm::vec3(1, 2, 3));
  EXPECT_NEAR(s.lights[1].color.r, 0.21404f, 1e-5f);
  // `light:` is a list of one; no light at all, the default one.
  EXPECT_EQ(evaluateText("light: {intensity: 2}\n").lights.size(), 1u);
  EXPECT_EQ(evaluateText("").lights.size(), 1u);
  // A --set of `lights` replaces a file's `light` (and the other way round).
  const std::vector<Override> sets = {parseOverride("lights=[{intensity: 1}, {position: [0, 0, 1]}]")};
  EXPECT_EQ(evaluate(parseTimeline(kBase + "light: {intensity: 2}\n", "t.yaml", sets), 0).lights.size(), 2u);
  EXPECT_EQ(errorOf("lights: [{direction: [0, 0, 1], position: [1, 1, 1]}]\n"),
            "t.yaml:6:43: error: lights[0].position: a light has a direction (directional) or a position (a point "
            "light), not both");
  EXPECT_EQ(errorOf("light: {intensity: 2}\nlights: [{intensity: 1}]\n"),
            "t.yaml:7:9: error: lights: write one light (light) or a list of them (lights), not both");
  EXPECT_EQ(errorOf("lights: []\n"), "t.yaml:6:9: error: lights: expected 1 to 8 lights, got 0");
  EXPECT_EQ(errorOf("light: {position: [1, 1, 1]}\n"),
            "t.yaml:6:9: error: light.position: unknown key (valid keys: direction, color, intensity, shadows)");
}

TEST(ShadingKeys, ShadowsPerLightWithAnAnimatableSoftness) {
  const scene::FrameState defaults = evaluateText("");
  EXPECT_TRUE(defaults.lights[0].shadows);
  EXPECT_FLOAT_EQ(defaults.lights[0].shadowSoftnessDegrees, 2.0f);
  const Timeline t = parseTimeline(kBase +
                                       "output: {fps: 10, duration: 1s}\n"
                                       "lights:\n"
                                       "  - {direction: [0, 0, -1], shadows: {enabled: true, softness: "
                                       "{keys: [{time: 0s, value: 0}, {time: 1s, value: 8}]}}}\n"
                                       "  - {position: [1, 2, 3], shadows: true}\n"
                                       "  - {position: [1, 2, 3], shadows: {enabled: false, softness: 5}}\n",
                                   "t.yaml");
  const scene::FrameState s = evaluate(t, 0.5);
  EXPECT_TRUE(s.lights[0].shadows);
  EXPECT_FLOAT_EQ(s.lights[0].shadowSoftnessDegrees, 4.0f);
  EXPECT_TRUE(s.lights[1].shadows) << "shadows: true is {enabled: true}";
  EXPECT_FLOAT_EQ(s.lights[1].shadowSoftnessDegrees, 2.0f);
  EXPECT_FALSE(s.lights[2].shadows);
  EXPECT_FLOAT_EQ(s.lights[2].shadowSoftnessDegrees, 5.0f);
  EXPECT_FALSE(evaluateText("light: {shadows: false}\n").lights[0].shadows);
  // A --set reaches them as `eval` names them.
  const std::vector<Override> sets = {parseOverride("light.shadows.enabled=false"),
                                      parseOverride("light.shadows.softness=0")};
  const scene::FrameState set = evaluate(parseTimeline(kBase, "t.yaml", sets), 0);
  EXPECT_FALSE(set.lights[0].shadows);
  EXPECT_EQ(set.lights[0].shadowSoftnessDegrees, 0.0f);
  EXPECT_EQ(errorOf("light: {shadows: {softness: 95}}\n"),
            "t.yaml:6:29: error: light.shadows.softness: must be between 0 and 90, got 95");
  EXPECT_EQ(errorOf("light: {shadows: {enabeld: true}}\n"),
            "t.yaml:6:19: error: light.shadows.enabeld: unknown key (did you mean 'enabled'?)");
  EXPECT_EQ(errorOf("light: {shadows: sometimes}\n"),
            "t.yaml:6:18: error: light.shadows: expected true or false, got 'sometimes'");
}

TEST(ShadingKeys, GlowDefaultsWrittenValuesAndMistakes) {
  EXPECT_FALSE(evaluateText("").glow.enabled);
  const scene::FrameState s = evaluateText(
      "output: {fps: 10, duration: 1s}\n"
      "glow: {enabled: true, color: [1, 0.5, 0], strength: {keys: [{time: 0s, value: 0}, {time: 1s, value: 2}]}, "
      "falloff: 8}\n",
      0.5);
  EXPECT_TRUE(s.glow.enabled);
  EXPECT_NEAR(s.glow.color.g, 0.21404f, 1e-4f) << "sRGB 0.5, decoded";
  EXPECT_FLOAT_EQ(s.glow.strength, 1.0f);
  EXPECT_FLOAT_EQ(s.glow.falloff, 8.0f);
  EXPECT_EQ(errorOf("glow: {falloff: 0}\n"), "t.yaml:6:17: error: glow.falloff: must be greater than 0, got 0");
  EXPECT_EQ(errorOf("glow: {strength: -1}\n"), "t.yaml:6:18: error: glow.strength: must be at least 0, got -1");
  EXPECT_EQ(errorOf("glow: {colour: [1, 1, 1]}\n"),
            "t.yaml:6:8: error: glow.colour: unknown key (did you mean 'color'?)");
}

TEST(ShadingKeys, SkyDefaultsAndWrittenValues) {
  EXPECT_TRUE(evaluateText("").sky.enabled);
  EXPECT_FALSE(evaluateText("sky: {enabled: false}\n").sky.enabled);
  const scene::FrameState s = evaluateText("sky: {bottom: [1, 1, 1], intensity: 0.5}\n");
  EXPECT_TRUE(s.sky.enabled);
  EXPECT_EQ(s.sky.bottom, glm::vec3(1));
  EXPECT_NEAR(s.sky.top.b, 0.60383f, 1e-4f) << "the default top, decoded from sRGB 0.8";
  EXPECT_FLOAT_EQ(s.sky.intensity, 0.5f);
}

}  // namespace fracaleido::timeline
