// --set PATH=VALUE: the argument's form, values applied before the typed parse (so they pass the
// file's own checks), and errors located at the flag. Messages are compared whole.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/hash.h"
#include "error_capture.h"
#include "timeline/overrides.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

using testing::errorOf;

// Lines:                       1
const std::string kBase =
    "version: 1\n"
    "output:\n"
    "  fps: 24\n"
    "  duration: 2s\n"
    "fractal:\n"
    "  scale: 2\n"
    "  operators:\n"
    "    - plane_fold: {normal: [1, 0, 0]}\n"
    "    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1}\n"
    "camera:\n"
    "  position: [0, 0, 4]\n"
    "  fov: {keys: [{time: 0s, value: 40}, {time: 2s, value: 60}]}\n"
    "coloring:\n"
    "  mode: orbit_trap\n";

Timeline withSets(const std::vector<std::string>& arguments, const std::string& yaml = kBase) {
  std::vector<Override> overrides;
  for (const std::string& argument : arguments) overrides.push_back(parseOverride(argument));
  return parseTimeline(yaml, "t.yaml", overrides);
}

std::string usageErrorOf(const std::string& argument) {
  try {
    parseOverride(argument);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ParseOverride, SplitsAtTheFirstEquals) {
  const Override scale = parseOverride("fractal.scale=2.1");
  EXPECT_EQ(scale.path, "fractal.scale");
  EXPECT_EQ(scale.value, "2.1");
  const Override deep = parseOverride("fractal.operators[3].sphere_fold.min_radius2=0.3");
  EXPECT_EQ(deep.path, "fractal.operators[3].sphere_fold.min_radius2");
  EXPECT_EQ(deep.value, "0.3");
  const Override vector = parseOverride("camera.position=[1, 2, 3]");
  EXPECT_EQ(vector.value, "[1, 2, 3]");
  EXPECT_EQ(parseOverride("a.b=x=y").value, "x=y");  // '=' in the value stays
  EXPECT_EQ(parseOverride("camera.position[1]=2").path, "camera.position[1]");
  EXPECT_EQ(parseOverride("a[0][1]=2").path, "a[0][1]");
  EXPECT_EQ(parseOverride("fractal.scale=").value, "");  // the reader says what an empty value lacks
  EXPECT_EQ(flagText(scale), "--set fractal.scale=2.1");
}

TEST(ParseOverride, RejectsBadFormsNamingTheFlag) {
  EXPECT_EQ(usageErrorOf("fractal.scale"),
            "fracaleido: error: --set: expected PATH=VALUE (e.g. fractal.scale=2.1), got 'fractal.scale'");
  EXPECT_EQ(usageErrorOf("=2"),
            "fracaleido: error: --set: expected PATH=VALUE (e.g. fractal.scale=2.1), got no path before '=' in '=2'");
  const std::string form =
      "': expected names joined by '.', each followed by any [INDEX]es, as `eval` prints them "
      "(fractal.operators[3].sphere_fold.min_radius2)";
  for (const std::string path : {"a..b", "ops[x]", ".a", "a.", "[0]", "a[]", "a[-1]", "a[+1]", "a[0]b", "a b", "a[1",
                                 "a]", "a[1 ]", "a[99999999999999999999999]", "a.[0]"}) {
    EXPECT_EQ(usageErrorOf(path + "=1"), "fracaleido: error: --set: malformed path '" + path + form) << path;
  }
}

TEST(Overrides, ReplaceScalarsVectorsEnumsAndOperatorParameters) {
  const Timeline t = withSets({"fractal.scale=2.5", "camera.position=[1, 2, 3]", "coloring.mode=solid",
                               "fractal.operators[1].sphere_fold.min_radius2=0.5"});
  EXPECT_FLOAT_EQ(t.fractal.scale.value, 2.5f);
  EXPECT_FALSE(t.fractal.scale.defaulted);
  EXPECT_EQ(t.camera.position.value, glm::vec3(1, 2, 3));
  EXPECT_EQ(t.coloring.mode.value, scene::ColoringMode::Solid);
  const OperatorItem& fold = t.fractal.operators[1];
  EXPECT_FLOAT_EQ(fold.number("min_radius2").value, 0.5f);
  EXPECT_FLOAT_EQ(fold.number("fixed_radius2").value, 1.0f);  // its neighbour is the file's
  // What was not overridden is the file's, at its place.
  EXPECT_EQ(t.camera.fovDegrees.loc.line, 12);
  EXPECT_TRUE(t.camera.fovDegrees.animated());
}

TEST(Overrides, SetAnOperatorsIterationsAndTheFoldsDistance) {
  const Timeline t =
      withSets({"fractal.operators[0].plane_fold.iterations=[1, 4]", "fractal.operators[0].plane_fold.distance=0.25"});
  const OperatorItem& fold = t.fractal.operators[0];
  EXPECT_EQ(fold.iterations, (fractal::IterationRange{1, 4}));
  EXPECT_FLOAT_EQ(fold.number("distance").value, 0.25f);
  // Written now, so the shader reads it (no literal), and the range is compiled in.
  EXPECT_EQ(operatorStack(t)[0], (fractal::StackEntry{fold.descriptor, true, 0}));
  EXPECT_EQ(errorOf([&] { withSets({"fractal.operators[1].sphere_fold.iterations=[3, 1]"}); }),
            "fracaleido: error: --set fractal.operators[1].sphere_fold.iterations=[3, 1]: "
            "fractal.operators[1].sphere_fold.iterations: the first iteration (3) comes after the last (1): expected "
            "[first, last] with first <= last");
}

TEST(Overrides, SetOneComponentOfAVector) {
  const Timeline t = withSets({"camera.position[1]=7"});
  EXPECT_EQ(t.camera.position.value, glm::vec3(0, 7, 4));
}

TEST(Overrides, CreateMissingKeysAndSections) {
  const Timeline t = withSets({"shading.ambient=0.3", "fractal.iterations=12", "fog.enabled=true"});
  EXPECT_FLOAT_EQ(t.shading.ambient.value, 0.3f);
  EXPECT_FLOAT_EQ(t.shading.diffuse.value, 0.8f);  // the rest of the new section: defaults
  EXPECT_EQ(t.fractal.iterations.value, 12);
  EXPECT_TRUE(t.fog.enabled.value);
  // A value from a flag is located at it.
  EXPECT_EQ(t.shading.ambient.loc.flag, "--set shading.ambient=0.3");
  EXPECT_TRUE(t.fractal.iterations.loc.fromFlag());
}

TEST(Overrides, AConstantReplacesAKeyframeTrackAndATrackAConstant) {
  const Timeline constant = withSets({"camera.fov=30"});
  EXPECT_FALSE(constant.camera.fovDegrees.animated());
  EXPECT_FLOAT_EQ(constant.camera.fovDegrees.at(1.0), 30.0f);
  const Timeline track = withSets({"fractal.scale={keys: [{time: 0s, value: 1.5}, {time: 2s, value: 2.5}]}"});
  ASSERT_TRUE(track.fractal.scale.animated());
  EXPECT_NEAR(track.fractal.scale.at(0.0), 1.5, 1e-6);
  EXPECT_NEAR(track.fractal.scale.at(2.0), 2.5, 1e-6);
  // A key of a track, by the track's own path.
  const Timeline key = withSets({"camera.fov.keys[1].value=80"});
  EXPECT_NEAR(key.camera.fovDegrees.at(2.0), 80, 1e-5);
}

TEST(Overrides, AWholeListIsSetLikeAnyValue) {
  const Timeline t = withSets({"fractal.operators=[{box_fold: {limit: 2}}]"});
  ASSERT_EQ(t.fractal.operators.size(), 1u);
  EXPECT_FLOAT_EQ(t.fractal.operators[0].number("limit").value, 2.0f);
}

TEST(Overrides, AWarningAboutAValueFromAFlagNamesTheFlag) {
  FileLoc flag;
  flag.flag = "--set camera.position=[0, 0, 1]";
  EXPECT_EQ((Warning{flag, "camera.position", "too close"}).text(),
            "fracaleido: warning: --set camera.position=[0, 0, 1]: camera.position: too close");
}

TEST(Overrides, TheLaterOfTwoForOnePathWins) {
  EXPECT_FLOAT_EQ(withSets({"fractal.scale=3", "fractal.scale=4"}).fractal.scale.value, 4.0f);
  const Timeline t = withSets({"camera.position=[1, 2, 3]", "camera.position[2]=9"});
  EXPECT_EQ(t.camera.position.value, glm::vec3(1, 2, 9));
}

TEST(Overrides, FpsSetByAFlagTimesTheFramesAndFrameKeys) {
  EXPECT_EQ(frameCount(withSets({"output.fps=30"})), 60);  // duration: 2s
  const Timeline t = withSets({"output.fps=10", "camera.fov={keys: [{frame: 0, value: 40}, {frame: 10, value: 60}]}"});
  EXPECT_NEAR(t.camera.fovDegrees.at(1.0), 60, 1e-5);  // frame 10 at 10 fps is 1 s
}

TEST(Overrides, EvalOfAnOverriddenTimelineEqualsEvalOfTheEditedFile) {
  std::string edited = kBase;
  edited.replace(edited.find("scale: 2"), 8, "scale: 2.25");
  edited.replace(edited.find("position: [0, 0, 4]"), 19, "position: [0.5, 0, 4]");
  edited += "shading:\n  specular: 0.5\n";
  const Timeline set = withSets({"fractal.scale=2.25", "camera.position[0]=0.5", "shading.specular=0.5"});
  EXPECT_EQ(evaluatedJson(set, 1.0), evaluatedJson(parseTimeline(edited, "t.yaml"), 1.0));
}

TEST(Overrides, TheHashCoversTheOverrides) {
  const Timeline plain = parseTimeline(kBase, "t.yaml");
  EXPECT_EQ(plain.contentHash, toHex(fnv1a64(kBase)));  // unchanged without overrides
  const Timeline a = withSets({"fractal.scale=3"});
  const Timeline b = withSets({"fractal.scale=4"});
  EXPECT_NE(a.contentHash, plain.contentHash);
  EXPECT_NE(a.contentHash, b.contentHash);
  EXPECT_EQ(a.contentHash, withSets({"fractal.scale=3"}).contentHash);
}

TEST(Overrides, AValueSharedThroughAnAliasChangesOnlyWhereThePathNamesIt) {
  const std::string yaml = kBase + "  point: &p [0.5, 0.5, 0.5]\nlight:\n  color: *p\n";
  const Timeline t = withSets({"coloring.point=[1, 1, 1]"}, yaml);
  EXPECT_EQ(t.coloring.point.value, glm::vec3(1));
  EXPECT_EQ(t.lights[0].color.value, glm::vec3(0.5f));
}

// Each case: the --set arguments, and the whole message of the error they lead to.
struct BadSet {
  const char* name;
  std::vector<std::string> sets;
  std::string expected;
};

void PrintTo(const BadSet& input, std::ostream* os) { *os << input.name; }

class OverrideErrors : public ::testing::TestWithParam<BadSet> {};

TEST_P(OverrideErrors, ReportTheFlagAndTheKey) {
  const BadSet& input = GetParam();
  EXPECT_EQ(errorOf([&] { validateTimeline(withSets(input.sets)); }), input.expected);
}

const BadSet kBadSets[] = {
    {"NotANumber",
     {"fractal.scale=abc"},
     "fracaleido: error: --set fractal.scale=abc: fractal.scale: expected a number, got 'abc'"},
    {"QuotedNumber",
     {"fractal.scale='2'"},
     "fracaleido: error: --set fractal.scale='2': fractal.scale: expected a number, got the string \"2\""},
    {"EmptyValue",
     {"fractal.scale="},
     "fracaleido: error: --set fractal.scale=: fractal.scale: expected a number, got an empty value"},
    {"RuleOfTheKey",
     {"fractal.scale=0"},
     "fracaleido: error: --set fractal.scale=0: fractal.scale: must not be zero, got 0"},
    {"VectorTooShort",
     {"camera.position=[1, 2]"},
     "fracaleido: error: --set camera.position=[1, 2]: camera.position: expected 3 numbers [x, y, z], got 2"},
    {"VectorComponent",
     {"camera.position=[1, x, 3]"},
     "fracaleido: error: --set camera.position=[1, x, 3]: camera.position[1]: expected a number, got 'x'"},
    {"EnumTypo",
     {"coloring.mode=sold"},
     "fracaleido: error: --set coloring.mode=sold: coloring.mode: expected 'orbit_trap', 'solid', 'origin_trap', "
     "'plane_trap' or 'point_trap', got 'sold' (did you mean 'solid'?)"},
    {"UnknownKey",
     {"shading.ambinet=0.3"},
     "fracaleido: error: --set shading.ambinet=0.3: shading.ambinet: unknown key (did you mean 'ambient'?)"},
    {"UnknownSection",
     {"shadnig.ambient=0.3"},
     "fracaleido: error: --set shadnig.ambient=0.3: shadnig: unknown key (did you mean 'shading'?)"},
    {"OperatorOutOfRange",
     {"fractal.operators[5].box_fold.limit=2"},
     "fracaleido: error: --set fractal.operators[5].box_fold.limit=2: fractal.operators: has no item [5] (it has 2: "
     "[0] to [1])"},
    {"OtherOperator",
     {"fractal.operators[1].box_fold.limit=2"},
     "fracaleido: error: --set fractal.operators[1].box_fold.limit=2: fractal.operators[1].box_fold: not in this "
     "operator: fractal.operators[1] is sphere_fold (set fractal.operators[1].sphere_fold.min_radius2 or "
     "fixed_radius2)"},
    {"OperatorNameLeftOut",
     {"fractal.operators[0].normal=[0, 1, 0]"},
     "fracaleido: error: --set fractal.operators[0].normal=[0, 1, 0]: fractal.operators[0].normal: not in this "
     "operator: fractal.operators[0] is plane_fold (set fractal.operators[0].plane_fold.normal or distance)"},
    {"OperatorWrittenWholeByAFlag",
     {"fractal.operators=[{box_fold: {}, limit: 2}]"},
     "fracaleido: error: --set fractal.operators=[{box_fold: {}, limit: 2}]: fractal.operators[0].limit: 'limit' is "
     "a parameter of box_fold: indent it under 'box_fold'"},
    {"OperatorParameterTypo",
     {"fractal.operators[1].sphere_fold.min_radius=0.3"},
     "fracaleido: error: --set fractal.operators[1].sphere_fold.min_radius=0.3: "
     "fractal.operators[1].sphere_fold.min_radius: unknown key (did you mean 'min_radius2'?)"},
    {"RadiiCrossed",
     {"fractal.operators[1].sphere_fold.min_radius2=2"},
     "fracaleido: error: --set fractal.operators[1].sphere_fold.min_radius2=2: fractal.operators[1].sphere_fold."
     "min_radius2: must be at most fixed_radius2 (1), got 2"},
    {"KeyInAScalar",
     {"fractal.scale.x=1"},
     "fracaleido: error: --set fractal.scale.x=1: fractal.scale: expected a map to set 'x' in, got 2"},
    {"IndexIntoAScalar",
     {"fractal.scale[0]=1"},
     "fracaleido: error: --set fractal.scale[0]=1: fractal.scale: expected a sequence to set item [0] of, got 2"},
    {"IndexPastAVector",
     {"camera.position[3]=1"},
     "fracaleido: error: --set camera.position[3]=1: camera.position: has no item [3] (it has 3: [0] to [2])"},
    {"IndexIntoATrack",
     {"camera.fov[0]=1"},
     "fracaleido: error: --set camera.fov[0]=1: camera.fov: is a keyframe track, not a list: set the whole value (it "
     "replaces the track) or one key's, camera.fov.keys[0].value"},
    {"IndexIntoAMissingValue",
     {"coloring.colors[1]=[1, 0, 0]"},
     "fracaleido: error: --set coloring.colors[1]=[1, 0, 0]: coloring.colors: is not in the timeline, so it has no "
     "item [1] (set the whole value: coloring.colors=...)"},
    {"BadYaml",
     {"camera.position=[1, 2"},
     "fracaleido: error: --set camera.position=[1, 2: camera.position: the value is not valid YAML: end of sequence "
     "flow not found"},
    {"SecondDocument",
     {"fractal.scale=1\n---\n2"},
     "fracaleido: error: --set fractal.scale=1\n---\n2: fractal.scale: expected one value, found a second YAML "
     "document (after '---')"},
    {"UnsupportedVersion",
     {"version=2"},
     "fracaleido: error: --set version=2: version: unsupported version 2 (this Fracaleido reads version 1)"},
    {"CameraAtItsTarget",
     {"camera.position=[0, 0, 0]"},
     "fracaleido: error: --set camera.position=[0, 0, 0]: camera.position: must differ from camera.look_at, both "
     "are [0, 0, 0]"},
    {"OutOfRange",
     {"fractal.iterations=2000"},
     "fracaleido: error: --set fractal.iterations=2000: fractal.iterations: must be between 1 and 1000, got 2000"},
};

INSTANTIATE_TEST_SUITE_P(All, OverrideErrors, ::testing::ValuesIn(kBadSets),
                         [](const ::testing::TestParamInfo<BadSet>& param) { return std::string(param.param.name); });

TEST(Overrides, ErrorsOfTheFileKeepTheirPlaceInMapsAnOverrideRebuilt) {
  std::string yaml = kBase;
  yaml.replace(yaml.find("  scale: 2\n"), 11, "  scale: 2\n  iterations: 0\n");  // line 7
  EXPECT_EQ(errorOf([&] { withSets({"fractal.scale=3"}, yaml); }),
            "t.yaml:7:15: error: fractal.iterations: must be between 1 and 1000, got 0");
  EXPECT_EQ(errorOf([&] { withSets({"fractal.operators[0].plane_fold.normal=[0, 1, 0]"}, kBase + "lihgt: {}\n"); }),
            "t.yaml:15:1: error: lihgt: unknown key (did you mean 'light'?)");
  // A section rebuilt around the override still names its own missing key at its place.
  EXPECT_EQ(errorOf([&] {
              withSets({"camera.fov=30"},
                       "version: 1\nfractal:\n  operators:\n    - box_fold: {}\ncamera:\n  up: [0, 1, 0]\n");
            }),
            "t.yaml:6:3: error: camera: missing required key 'position'");
}

TEST(Overrides, AValueLeftAsTheFileHasItIsUnchanged) {
  // The same text the file has: every value, and its place, as without the override except the one set.
  const Timeline t = withSets({"fractal.operators[1].sphere_fold.fixed_radius2=1"});
  const Timeline plain = parseTimeline(kBase, "t.yaml");
  EXPECT_EQ(evaluatedJson(t, 0.5), evaluatedJson(plain, 0.5));
  EXPECT_EQ(t.fractal.operators[1].loc.line, plain.fractal.operators[1].loc.line);
  EXPECT_EQ(t.fractal.scale.loc.line, 6);
}

}  // namespace
// The length is frames or duration: --set of one replaces the other the file gives.
TEST(Overrides, FramesReplaceDurationAndDurationReplacesFrames) {
  EXPECT_EQ(frameCount(withSets({"output.frames=10"})), 10);  // kBase: duration 2s
  std::string withFrames = kBase;
  withFrames.replace(withFrames.find("  duration: 2s\n"), 15, "  frames: 48\n");
  EXPECT_EQ(frameCount(withSets({"output.duration=1s"}, withFrames)), 24);
  EXPECT_EQ(frameCount(withSets({"output.frames=10", "output.duration=3s"})), 72);  // the later one
}

}  // namespace fracaleido::timeline
