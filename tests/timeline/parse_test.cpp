// Timelines that parse: defaults, the seed's presets, every key, locations.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/hash.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

const std::string kFixtures = std::string(FRACALEIDO_TEST_DATA) + "/timeline/fixtures/";

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void expectVec3(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-6f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

glm::vec3 planeNormal(const scene::FrameState& s, size_t i) { return s.fractal.operators.at(i).vector("normal"); }

// sRGB-decoded defaults, from the IEC 61966-2-1 formula (computed outside the code under test).
constexpr float kLinear03 = 0.0732389559f, kLinear01 = 0.0100228256f, kLinear02 = 0.0331047666f,
                kLinear08 = 0.603827339f, kLinear05 = 0.214041140f;

TEST(TimelineParse, MinimalTimelineResolvesEveryFrameStateField) {
  const Timeline t = loadTimelineFile(kFixtures + "minimal.yaml");
  const scene::FrameState s = evaluate(t, 0.0);

  EXPECT_EQ(s.timeSeconds, 0.0);
  EXPECT_EQ(s.frame, 0);
  EXPECT_EQ(s.resolution, glm::ivec2(1280, 720));

  EXPECT_EQ(s.fractal.iterations, 25);
  EXPECT_EQ(s.fractal.scale, 2.0f);
  EXPECT_FALSE(s.fractal.offsetIsPosition);
  expectVec3(s.fractal.offset, {-1, -1, -1});
  ASSERT_EQ(s.fractal.operators.size(), 1u);
  EXPECT_EQ(s.fractal.operators[0].number("limit"), 1.0f);

  expectVec3(s.camera.position, {0, 0, 4});
  expectVec3(s.camera.lookAt, {0, 0, 0});
  expectVec3(s.camera.up, {0, 1, 0});
  EXPECT_EQ(s.camera.fovDegrees, 60.0f);
  EXPECT_EQ(s.camera.rollDegrees, 0.0f);

  EXPECT_EQ(s.march.maxSteps, 200);
  EXPECT_FLOAT_EQ(s.march.maxDistance, 29.0f);  // auto: |(0,0,4)| + 25
  EXPECT_EQ(s.march.detail, 1.0f);
  EXPECT_EQ(s.march.samples, 4);
  EXPECT_EQ(s.march.overRelaxation, 1.0f);  // the seed's plain march unless asked

  expectVec3(s.lights[0].direction, {-0.577350269f, -0.577350269f, -0.577350269f});
  expectVec3(s.lights[0].color, {1, 1, 1});
  EXPECT_EQ(s.lights[0].intensity, 1.0f);
  EXPECT_TRUE(s.lights[0].shadows);
  EXPECT_EQ(s.lights[0].shadowSoftnessDegrees, 2.0f);
  EXPECT_TRUE(s.sky.enabled);

  EXPECT_FLOAT_EQ(s.shading.ambient, 0.4f);
  EXPECT_FLOAT_EQ(s.shading.diffuse, 0.8f);
  EXPECT_FLOAT_EQ(s.shading.specular, 0.3f);
  EXPECT_FLOAT_EQ(s.shading.shininess, 32.0f);

  EXPECT_EQ(s.coloring.mode, scene::ColoringMode::OrbitTrap);
  expectVec3(s.coloring.colors[0], {1, kLinear03, kLinear01});
  expectVec3(s.coloring.colors[1], {kLinear02, kLinear08, kLinear03});
  expectVec3(s.coloring.colors[2], {kLinear01, kLinear03, 1});
  expectVec3(s.coloring.solid, {kLinear08, kLinear08, kLinear08});

  EXPECT_TRUE(s.ao.enabled);
  EXPECT_FLOAT_EQ(s.ao.radius, 0.2f);
  EXPECT_EQ(s.ao.directions, 8);
  EXPECT_EQ(s.ao.steps, 6);
  EXPECT_FLOAT_EQ(s.ao.strength, 2.0f);

  expectVec3(s.background, {0, 0, 0});
  EXPECT_EQ(s.exposure, 0.0f);

  // What FrameState does not carry, the Timeline does.
  EXPECT_EQ(t.version, 1);
  EXPECT_EQ(frameCount(t), 240);  // 8 s at 30 fps
  EXPECT_EQ(t.output.fps.value, 30.0);
  EXPECT_FALSE(t.render.maxDistance.has_value());  // auto
  EXPECT_EQ(t.ao.mode.value, AoMode::Hbao);
  EXPECT_EQ(t.colorManagement.config.value, "builtin");
  EXPECT_EQ(t.colorManagement.display.value, "sRGB");
  EXPECT_EQ(t.colorManagement.view.value, "Standard");
}

TEST(TimelineParse, DefaultsAreLocatedAtTheMapTheyWouldBeWrittenIn) {
  const Timeline t =
      parseTimeline("version: 1\nfractal:\n  operators: [box_fold: {}]\ncamera:\n  position: [0, 0, 4]\n", "t.yaml");
  EXPECT_TRUE(t.camera.up.defaulted);
  EXPECT_EQ(t.camera.up.loc.toString(), "t.yaml:5:3");  // the camera map
  EXPECT_FALSE(t.camera.position.defaulted);
  EXPECT_EQ(t.camera.position.loc.toString(), "t.yaml:5:13");
  EXPECT_TRUE(t.lights[0].direction.defaulted);
  EXPECT_EQ(t.lights[0].direction.loc.toString(), "t.yaml:1:1");  // no light section: the root map
  EXPECT_EQ(t.background.loc.toString(), "t.yaml:1:1");
}

TEST(TimelineParse, WrittenValuesKeepTheirLineAndColumn) {
  const Timeline t = loadTimelineFile(kFixtures + "every_key.yaml");
  const std::string file = kFixtures + "every_key.yaml";
  EXPECT_EQ(t.displayPath, file);
  EXPECT_EQ(t.output.resolution.loc.toString(), file + ":4:15");
  EXPECT_EQ(t.camera.fovDegrees.loc.toString(), file + ":26:8");
  EXPECT_EQ(t.coloring.colors[1].loc.toString(), file + ":40:23");
  EXPECT_EQ(t.fractal.operators[1].loc.toString(), file + ":19:7");
  EXPECT_EQ(t.fractal.operators[1].number("angle").loc.toString(), file + ":19:42");
  EXPECT_EQ(t.colorManagement.exposure.loc.toString(), file + ":54:13");
  EXPECT_EQ(t.render.overRelaxation.loc.toString(), file + ":12:20");
  EXPECT_EQ(t.sky.intensity.loc.toString(), file + ":59:14");
  EXPECT_EQ(t.lights[0].shadowSoftness.loc.toString(), file + ":32:38");
  EXPECT_TRUE(t.lights[0].shadows.value);
  EXPECT_EQ(t.glow.falloff.loc.toString(), file + ":64:12");
  EXPECT_TRUE(t.glow.enabled.value);
  EXPECT_TRUE(t.sky.enabled.value);
  EXPECT_EQ(t.sky.top.value, glm::vec3(0.9f, 0.9f, 1));
}

TEST(TimelineParse, DevilsHedronPresetParsesToTheSeedNumbers) {
  const Timeline t = loadTimelineFile(kFixtures + "devils_hedron.yaml");
  const scene::FrameState s = evaluate(t, 0.0);
  EXPECT_EQ(s.fractal.iterations, 25);
  EXPECT_EQ(s.fractal.scale, 2.0f);
  expectVec3(s.fractal.offset, {-1, -1, -1});
  EXPECT_FALSE(s.fractal.offsetIsPosition);
  ASSERT_EQ(s.fractal.operators.size(), 4u);
  // 0.71 normalised: 1/sqrt(2).
  expectVec3(planeNormal(s, 0), {0.70710678f, 0.70710678f, 0});
  expectVec3(planeNormal(s, 1), {0.70710678f, 0, 0.70710678f});
  expectVec3(planeNormal(s, 2), {0, 0.70710678f, 0.70710678f});
  const fractal::Operator& sphere = s.fractal.operators[3];
  EXPECT_FLOAT_EQ(sphere.number("min_radius2"), 0.25f);
  EXPECT_FLOAT_EQ(sphere.number("fixed_radius2"), 1.0f);
  const fractal::OperatorDescriptor* fold = &fractal::operatorNamed("plane_fold");
  // The folds' distance (parameter 1) left at 0: the shader takes it as a literal.
  const fractal::StackEntry defaultedFold{fold, false, 1u << 1};
  EXPECT_EQ(operatorStack(t), (fractal::OperatorStack{defaultedFold, defaultedFold, defaultedFold,
                                                      &fractal::operatorNamed("sphere_fold")}));
  EXPECT_EQ(s.resolution, glm::ivec2(640, 360));
  EXPECT_EQ(frameCount(t), 48);
}

TEST(TimelineParse, MoonflakePresetParsesToTheSeedNumbers) {
  const Timeline t = loadTimelineFile(kFixtures + "moonflake.yaml");
  const scene::FrameState s = evaluate(t, 0.0);
  EXPECT_EQ(s.fractal.scale, 2.5f);
  expectVec3(s.fractal.offset, {-2, -1, 0});
  ASSERT_EQ(s.fractal.operators.size(), 4u);
  expectVec3(planeNormal(s, 0), {0.70710678f, -0.70710678f, 0});
  expectVec3(planeNormal(s, 1), {0.70710678f, 0, -0.70710678f});
  expectVec3(planeNormal(s, 2), {0, 0.70710678f, -0.70710678f});
  const fractal::Operator& sphere = s.fractal.operators[3];
  EXPECT_FLOAT_EQ(sphere.number("min_radius2"), 0.25f);
  EXPECT_FLOAT_EQ(sphere.number("fixed_radius2"), 1.0f);
  EXPECT_FLOAT_EQ(s.march.maxDistance, 30.0f);  // auto: |(3,4,0)| + 25
}

TEST(TimelineParse, EveryKeyIsRead) {
  const Timeline t = loadTimelineFile(kFixtures + "every_key.yaml");
  const scene::FrameState s = evaluate(t, 0.0);

  EXPECT_EQ(s.resolution, glm::ivec2(320, 240));
  EXPECT_EQ(t.output.fps.value, 24.0);
  EXPECT_EQ(frameCount(t), 10);

  EXPECT_EQ(s.march.maxSteps, 300);
  EXPECT_FLOAT_EQ(s.march.maxDistance, 12.5f);
  EXPECT_FLOAT_EQ(s.march.detail, 2.0f);
  EXPECT_EQ(s.march.samples, 4);
  EXPECT_FLOAT_EQ(s.march.overRelaxation, 1.3f);

  EXPECT_EQ(s.fractal.iterations, 12);
  EXPECT_FLOAT_EQ(s.fractal.scale, -1.5f);
  EXPECT_TRUE(s.fractal.offsetIsPosition);
  ASSERT_EQ(s.fractal.operators.size(), 4u);
  expectVec3(planeNormal(s, 0), {0, 0.6f, 0.8f});
  const fractal::Operator& rotation = s.fractal.operators[1];
  expectVec3(rotation.vector("axis"), {0, 0, 1});
  EXPECT_FLOAT_EQ(rotation.number("angle"), 90.0f);
  EXPECT_FLOAT_EQ(s.fractal.operators[2].number("limit"), 0.5f);
  const fractal::Operator& sphere = s.fractal.operators[3];
  EXPECT_FLOAT_EQ(sphere.number("min_radius2"), 0.5f);
  EXPECT_FLOAT_EQ(sphere.number("fixed_radius2"), 2.0f);

  expectVec3(s.camera.position, {1, 2, 3});
  expectVec3(s.camera.lookAt, {0, 1, 0});
  expectVec3(s.camera.up, {0, 0, 1});  // [0, 0, 5] normalised
  EXPECT_FLOAT_EQ(s.camera.fovDegrees, 45.0f);
  EXPECT_FLOAT_EQ(s.camera.rollDegrees, 10.0f);
  expectVec3(t.camera.up.value, {0, 0, 5});  // the Timeline keeps it as written

  expectVec3(s.lights[0].direction, {0, 0, -1});
  expectVec3(s.lights[0].color, {kLinear05, kLinear05, kLinear05});
  expectVec3(t.lights[0].color.value, {0.5f, 0.5f, 0.5f});  // sRGB as authored
  EXPECT_FLOAT_EQ(s.lights[0].intensity, 2.0f);

  EXPECT_FLOAT_EQ(s.shading.ambient, 0.1f);
  EXPECT_FLOAT_EQ(s.shading.diffuse, 0.7f);
  EXPECT_FLOAT_EQ(s.shading.specular, 0.3f);
  EXPECT_FLOAT_EQ(s.shading.shininess, 16.0f);

  EXPECT_EQ(s.coloring.mode, scene::ColoringMode::Solid);
  expectVec3(s.coloring.colors[0], {0, 0, 0});
  expectVec3(s.coloring.colors[1], {kLinear05, kLinear05, kLinear05});
  expectVec3(s.coloring.colors[2], {1, 1, 1});
  // 0.04045 is the end of the sRGB curve's linear segment: 0.04045 / 12.92.
  expectVec3(s.coloring.solid, {kLinear05, 0.00313080495f, 1});

  EXPECT_FALSE(s.ao.enabled);
  EXPECT_EQ(t.ao.mode.value, AoMode::De);
  EXPECT_FLOAT_EQ(s.ao.radius, 0.2f);
  EXPECT_EQ(s.ao.directions, 4);
  EXPECT_EQ(s.ao.steps, 3);
  EXPECT_FLOAT_EQ(s.ao.strength, 0.5f);

  expectVec3(s.background, {kLinear05, kLinear05, kLinear05});
  EXPECT_EQ(t.colorManagement.config.value, "studio.ocio");
  EXPECT_EQ(t.colorManagement.display.value, "Rec.1886");
  EXPECT_EQ(t.colorManagement.view.value, "Film");
  EXPECT_FLOAT_EQ(s.exposure, -1.5f);
}

TEST(TimelineParse, SrgbColoursAreDecodedToLinear) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal: {operators: [box_fold: {}]}\ncamera: {position: [0, 0, 4]}\n"
      "light: {color: [0.5, 0.5, 0.5]}\nbackground: [0.5, 0.02, 1]\n",
      "t.yaml");
  const scene::FrameState s = evaluate(t, 0.0);
  EXPECT_NEAR(s.lights[0].color.r, 0.21404f, 1e-5f);
  EXPECT_NEAR(s.background.r, 0.21404f, 1e-5f);
  EXPECT_NEAR(s.background.g, 0.02f / 12.92f, 1e-7f);  // the linear segment
  EXPECT_EQ(s.background.b, 1.0f);
}

TEST(TimelineParse, MaxDistanceAutoIsCameraDistancePlus25) {
  const std::string base = "version: 1\nfractal: {operators: [box_fold: {}]}\ncamera: {position: [2, 3, 6]}\n";
  EXPECT_FLOAT_EQ(evaluate(parseTimeline(base, "t.yaml"), 0).march.maxDistance, 32.0f);  // |(2,3,6)| = 7
  EXPECT_FLOAT_EQ(evaluate(parseTimeline(base + "render: {max_distance: auto}\n", "t.yaml"), 0).march.maxDistance,
                  32.0f);
  EXPECT_FLOAT_EQ(evaluate(parseTimeline(base + "render: {max_distance: 7.5}\n", "t.yaml"), 0).march.maxDistance, 7.5f);
}

TEST(TimelineParse, AnEmptySectionTakesEveryDefault) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal:\n  operators:\n    - sphere_fold:\ncamera:\n  position: [0, 0, 4]\nlight:\nao:\n",
      "t.yaml");
  const scene::FrameState s = evaluate(t, 0);
  expectVec3(s.lights[0].direction, {-0.577350269f, -0.577350269f, -0.577350269f});
  EXPECT_EQ(s.ao.directions, 8);
  const fractal::Operator& sphere = s.fractal.operators.at(0);
  EXPECT_EQ(sphere.number("min_radius2"), 0.25f);
  EXPECT_EQ(sphere.number("fixed_radius2"), 1.0f);
}

TEST(TimelineParse, NumbersInYamlSpellings) {
  const Timeline t = parseTimeline(
      "version: 1\nfractal: {scale: +1.5e0, iterations: 1e1, operators: [box_fold: {limit: .5}]}\n"
      "camera: {position: [0, 0, 4], fov: 9E1}\n",
      "t.yaml");
  EXPECT_EQ(t.fractal.scale.value, 1.5f);
  EXPECT_EQ(t.fractal.iterations.value, 10);  // an integral value in exponent form is an integer
  EXPECT_EQ(t.fractal.operators[0].number("limit").value, 0.5f);
  EXPECT_EQ(t.camera.fovDegrees.value, 90.0f);
}

TEST(TimelineParse, ContentHashIsFnv1aOfTheText) {
  const std::string text = readText(kFixtures + "minimal.yaml");
  const Timeline t = parseTimeline(text, "minimal.yaml");
  EXPECT_EQ(t.contentHash, toHex(fnv1a64(text)));
  EXPECT_EQ(t.contentHash.size(), 16u);
  // Pinned: the hash is written into output metadata and must not change between builds.
  const std::string tiny = "version: 1\nfractal: {operators: [box_fold: {}]}\ncamera: {position: [0, 0, 4]}\n";
  EXPECT_EQ(parseTimeline(tiny, "a").contentHash, parseTimeline(tiny, "b").contentHash);
  EXPECT_EQ(toHex(fnv1a64("version: 1\n")), "248c57ca18116db2");
}

// yaml-cpp 0.7 accepts a repeated key silently and keeps both entries in iteration order:
// the parser's duplicate-key check relies on exactly that.
TEST(TimelineParse, YamlCppKeepsBothEntriesOfADuplicateKey) {
  const YAML::Node map = YAML::Load("fov: 50\nroll: 0\nfov: 60\n");
  std::vector<std::string> keys;
  for (const auto& entry : map) keys.push_back(entry.first.Scalar() + "=" + entry.second.Scalar());
  EXPECT_EQ(keys, (std::vector<std::string>{"fov=50", "roll=0", "fov=60"}));
}

// The examples users copy (timelines/, not the sweep files in timelines/sweeps/) must stay valid.
TEST(TimelineParse, ShippedTimelinesValidate) {
  const std::filesystem::path folder = std::filesystem::path(FRACALEIDO_SOURCE_DIR) / "timelines";
  if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << "no timelines/ folder";
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".yaml") continue;
    try {
      validateTimeline(loadTimelineFile(entry.path()));
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(TimelineParse, UnreadableFileIsAnInputErrorWithThePath) {
  const std::string missing = kFixtures + "no_such_file.yaml";
  try {
    loadTimelineFile(missing);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": error: cannot read file: No such file or directory");
    EXPECT_EQ(e.key(), "");
  }
  try {
    loadTimelineFile(kFixtures);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kFixtures + ": error: cannot read file: it is a directory");
  }
}

}  // namespace
}  // namespace fracaleido::timeline
