// `fracaleido eval`'s JSON: its shape for a static timeline, and the value of every
// interpolation at a time, computed by hand.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

// The number after "key": in the JSON (the first such key).
double jsonNumber(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) throw std::runtime_error("no " + key + " in " + json);
  return std::stod(json.substr(at + key.size() + 4));
}

// camera.roll as a track with these keys (a value without limits: any curve shape shows).
std::string rollJson(const std::string& track, double t) {
  const Timeline timeline = parseTimeline(
      "version: 1\nfractal: {operators: [box_fold: {}]}\ncamera:\n  position: [0, 0, 4]\n  roll: " + track + "\n",
      "t.yaml");
  return evaluatedJson(timeline, t);
}
double rollAt(const std::string& track, double t) { return jsonNumber(rollJson(track, t), "roll"); }

TEST(EvalJson, MirrorsTheTimelineWithEveryDefaultResolved) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal:\n  operators:\n    - plane_fold: {normal: [1, 1, 0]}\n"
      "    - rotation: {axis: [0, 0, 2], angle: 15}\n    - box_fold: {}\n    - sphere_fold: {}\n"
      "camera: {position: [0, 3, 4]}\noutput: {fps: 24, duration: 2s}\n",
      "t.yaml");
  // max_distance `auto` is |position| + 25 = 30; directions are unit; frame 36 shows 1.5 s.
  EXPECT_EQ(
      evaluatedJson(t, 1.5),
      "{\n"
      "  \"time\": 1.5,\n"
      "  \"frame\": 36,\n"
      "  \"output\": {\"resolution\": [1280, 720], \"fps\": 24, \"frames\": 48, \"duration\": 2},\n"
      "  \"render\": {\"max_steps\": 200, \"max_distance\": 30, \"detail\": 1, \"samples\": 4, \"over_relaxation\": "
      "1, \"shutter\": 0},\n"
      "  \"fractal\": {\n"
      "    \"iterations\": 25,\n"
      "    \"scale\": 2,\n"
      "    \"offset\": [-1, -1, -1],\n"
      "    \"operators\": [\n"
      "      {\"plane_fold\": {\"normal\": [0.70710677, 0.70710677, 0], \"distance\": 0}},\n"
      "      {\"rotation\": {\"axis\": [0, 0, 1], \"angle\": 15}},\n"
      "      {\"box_fold\": {\"limit\": 1}},\n"
      "      {\"sphere_fold\": {\"min_radius2\": 0.25, \"fixed_radius2\": 1}}\n"
      "    ]\n"
      "  },\n"
      "  \"camera\": {\"position\": [0, 3, 4], \"look_at\": [0, 0, 0], \"up\": [0, 1, 0], \"fov\": 60, \"roll\": 0, "
      "\"aperture\": 0, \"focus_distance\": 5},\n"
      "  \"light\": {\"direction\": [-0.57735026, -0.57735026, -0.57735026], \"color\": [1, 1, 1], \"intensity\": 1, "
      "\"shadows\": {\"enabled\": true, \"softness\": 2}},\n"
      "  \"shading\": {\"ambient\": 0.4, \"diffuse\": 0.8, \"specular\": 0.3, \"shininess\": 32},\n"
      "  \"coloring\": {\"mode\": \"orbit_trap\", \"colors\": [[1, 0.3, 0.1], [0.2, 0.8, 0.3], [0.1, 0.3, 1]], "
      "\"color\": [0.8, 0.8, 0.8], \"point\": [1, 1, 1], \"plane\": {\"normal\": [0, 0, 1], \"distance\": 0}, "
      "\"palette\": {\"a\": [0.55, 0.5, 0.45], \"b\": [0.4, 0.35, 0.3], \"c\": [1, 1, 1], \"d\": [0, 0.15, 0.3]}, "
      "\"palette_frequency\": 1, \"palette_offset\": 0},\n"
      "  \"ao\": {\"enabled\": true, \"mode\": \"hbao\", \"radius\": 0.2, \"directions\": 8, \"steps\": 6, "
      "\"strength\": 2, \"angle_bias\": 10, \"blur_radius\": 4, \"blur_sharpness\": 25},\n"
      "  \"background\": [0, 0, 0],\n"
      "  \"fog\": {\"enabled\": false, \"density\": 0.1},\n"
      "  \"color_management\": {\"config\": \"builtin\", \"display\": \"sRGB\", \"view\": \"Standard\", \"exposure\": "
      "0},\n"
      "  \"sky\": {\"enabled\": true, \"top\": [0.65, 0.7, 0.8], \"bottom\": [0.2, 0.18, 0.16], \"intensity\": 1},\n"
      "  \"glow\": {\"enabled\": false, \"color\": [0.4, 0.6, 1], \"strength\": 0.5, \"falloff\": 20}\n"
      "}\n");
}

TEST(EvalJson, ALightListPrintsAsAList) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal:\n  operators: [box_fold: {}]\ncamera:\n  position: [0, 0, 4]\n"
      "lights: [{direction: [0, 0, -1], shadows: true},\n"
      "         {position: [1, 2, 3], color: [1, 0.5, 0], intensity: 3, shadows: {enabled: true, softness: 0}}]\n",
      "t.yaml");
  const std::string json = evaluatedJson(t, 0);
  EXPECT_NE(json.find("  \"lights\": [{\"direction\": [0, 0, -1], \"color\": [1, 1, 1], \"intensity\": 1, "
                      "\"shadows\": {\"enabled\": true, \"softness\": 2}}, "
                      "{\"position\": [1, 2, 3], \"color\": [1, 0.5, 0], \"intensity\": 3, "
                      "\"shadows\": {\"enabled\": true, \"softness\": 0}}],\n"),
            std::string::npos)
      << json;
  EXPECT_EQ(json.find("\"light\":"), std::string::npos);
}

TEST(EvalJson, TheSkyAsWrittenAndAnimated) {
  const Timeline t = parseTimeline(
      "version: 1\noutput: {fps: 10, duration: 1s}\nfractal:\n  operators: [box_fold: {}]\n"
      "camera:\n  position: [0, 0, 4]\n"
      "sky: {enabled: true, top: [1, 0.5, 0], intensity: {keys: [{time: 0s, value: 0}, {time: 1s, value: 2}]}}\n",
      "t.yaml");
  EXPECT_NE(evaluatedJson(t, 0.5).find("  \"sky\": {\"enabled\": true, \"top\": [1, 0.5, 0], \"bottom\": [0.2, 0.18, "
                                       "0.16], \"intensity\": 1},\n"),
            std::string::npos)
      << evaluatedJson(t, 0.5);
  // The frame's colours are linear: sRGB 0.5 is 0.214.
  const scene::FrameState s = evaluate(t, 1.0);
  EXPECT_TRUE(s.sky.enabled);
  EXPECT_NEAR(s.sky.top.y, 0.21404f, 1e-4f);
  EXPECT_FLOAT_EQ(s.sky.intensity, 2.0f);
}

TEST(EvalJson, AnOperatorsIterationRangeAndTheTranslate) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal:\n  iterations: 6\n  operators:\n"
      "    - translate: {offset: [0, 0, -1], iterations: [2, 4]}\n"
      "    - plane_fold: {normal: [0, 0, 2], distance: 0.5}\n"
      "camera:\n  position: [0, 0, 4]\n",
      "t.yaml");
  const std::string json = evaluatedJson(t, 0);
  EXPECT_NE(json.find("{\"translate\": {\"offset\": [0, 0, -1], \"iterations\": [2, 4]}},\n"
                      "      {\"plane_fold\": {\"normal\": [0, 0, 1], \"distance\": 0.5}}\n"),
            std::string::npos)
      << json;
}

TEST(EvalJson, EveryInterpolationAtATimeByHand) {
  // Two keys, 0 s: 2 and 2 s: 6, at 0.5 s (u = 0.25).
  const auto two = [](const std::string& how) {
    return rollAt("{keys: [{time: 0, value: 2" + how + "}, {time: 2, value: 6}]}", 0.5);
  };
  EXPECT_EQ(two(", interpolation: step"), 2);
  EXPECT_EQ(two(""), 3) << "linear is the default";
  EXPECT_EQ(two(", interpolation: smooth"), 2.625) << "2 + 4 * (3 u^2 - 2 u^3) = 2 + 4 * 0.15625";
  EXPECT_EQ(two(", ease: in_quad"), 2.25) << "2 + 4 * u^2";
  EXPECT_EQ(two(", ease: out_quad"), 3.75) << "2 + 4 * (1 - (1 - u)^2)";
  EXPECT_EQ(two(", ease: in_out_cubic"), 2.25) << "2 + 4 * 4 u^3 = 2 + 4 * 0.0625";
  // catmull_rom through (0, 0), (1, 1), (3, 5): the tangent at 1 s is (5 - 0) / (3 - 0); at
  // 2 s, hermite(1, 5, 5/3, 0, h = 2, u = 0.5) = 0.5 + 0.125 * 2 * 5/3 + 2.5.
  EXPECT_NEAR(
      rollAt("{interpolation: catmull_rom, keys: [{time: 0, value: 0}, {time: 1, value: 1}, {time: 3, value: 5}]}", 2),
      3 + 5.0 / 12, 1e-6);
  // monotone through (0, 0), (1, 1), (2, 1): tangent 1 (one-sided) at 0 s, 0 at the flat
  // 1 s; at 0.5 s hermite(0, 1, 1, 0, 1, 0.5) = 0.125 + 0.5; flat afterwards.
  const std::string monotone =
      "{interpolation: monotone, keys: [{time: 0, value: 0}, {time: 1, value: 1}, {time: 2, value: 1}]}";
  EXPECT_EQ(rollAt(monotone, 0.5), 0.625);
  EXPECT_EQ(rollAt(monotone, 1.5), 1);
  // bezier from (0, 0) to (1, 1) with handles out [0.5, 1] and in [-0.5, 0]: x(s) is
  // symmetric about s = 0.5, so at 0.5 s the value is y(0.5) = 3/8 + 3/8 + 1/8.
  EXPECT_NEAR(rollAt("{keys: [{time: 0, value: 0, interpolation: bezier, handles: {out: [0.5, 1]}}, "
                     "{time: 1, value: 1, handles: {in: [-0.5, 0]}}]}",
                     0.5),
              0.875, 1e-9);
  // log space: the geometric mean halfway.
  EXPECT_NEAR(rollAt("{space: log, keys: [{time: 0, value: 1}, {time: 2, value: 9}]}", 1), 3, 1e-6);
}

TEST(EvalJson, OutsideTheKeys) {
  const std::string keys = "keys: [{time: 1, value: 10}, {time: 2, value: 20}]";
  EXPECT_EQ(rollAt("{" + keys + "}", 0), 10) << "hold before the first key";
  EXPECT_EQ(rollAt("{" + keys + "}", 5), 20) << "and after the last";
  EXPECT_EQ(rollAt("{extrapolate: linear, " + keys + "}", 3.5), 35);
  EXPECT_EQ(rollAt("{extrapolate: loop, " + keys + "}", 3.25), 12.5) << "3.25 s is 1.25 s, two periods on";
}

TEST(EvalJson, DirectionsFovAndIntegersByHand) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal:\n  iterations: {keys: [{time: 0, value: 10}, {time: 1, value: 20}]}\n"
      "  operators: [box_fold: {}]\ncamera:\n  position: [0, 0, 4]\n"
      "  fov: {keys: [{time: 0, value: 90}, {time: 1, value: 30}]}\n"
      "light: {direction: {keys: [{time: 0, value: [1, 0, 0]}, {time: 1, value: [0, 0, 1]}]}}\n",
      "t.yaml");
  const std::string json = evaluatedJson(t, 0.26);
  EXPECT_EQ(jsonNumber(json, "iterations"), 13) << "12.6 rounded";
  // fov: tan(45) = 1 and tan(15) = 0.2679 interpolated in log: tan(fov/2) = 0.2679^0.26.
  const double pi = std::numbers::pi;
  EXPECT_NEAR(jsonNumber(json, "fov"), 2 * std::atan(std::pow(std::tan(pi / 12), 0.26)) * 180 / pi, 1e-4);
  // slerp a quarter turn: 0.26 of 90 degrees from +x towards +z.
  EXPECT_NE(json.find("\"direction\": [0.91775465, 0, 0.3971479]"), std::string::npos) << json;
  EXPECT_NEAR(std::cos(0.26 * pi / 2), 0.91775465, 1e-7);
  EXPECT_NEAR(std::sin(0.26 * pi / 2), 0.3971479, 1e-7);  // the shortest float that reads back
}

TEST(EvalJson, ReportsTheErrorsEvaluateReports) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal: {operators: [box_fold: {}]}\ncamera: {position: [0, 0, 4], look_at: [0, 0, 4]}\n",
      "t.yaml");
  EXPECT_THROW(evaluatedJson(t, 0), InputError);
}

}  // namespace
}  // namespace fracaleido::timeline
