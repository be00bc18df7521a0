// Bad timelines: each case asserts the whole message, "PATH:LINE:COL: error: KEY: message".
// Lines and columns are 1-based. Most cases edit one line of kBase:
//   1 version: 1
//   2 fractal:
//   3   operators:
//   4     - box_fold: {}
//   5 camera:
//   6   position: [0, 0, 4]
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

const std::string kHead = "version: 1\nfractal:\n  operators:\n";
const std::string kOperator = "    - box_fold: {}\n";
const std::string kCamera = "camera:\n  position: [0, 0, 4]\n";
const std::string kBase = kHead + kOperator + kCamera;

// kBase with `operatorLine` in place of line 4.
std::string withOperator(const std::string& operatorLine) { return kHead + operatorLine + "\n" + kCamera; }
// kBase with lines appended to the camera map (from line 7).
std::string withCamera(const std::string& lines) { return kBase + lines + "\n"; }

std::string manyOperators(int count) {
  std::string text = kHead;
  for (int i = 0; i < count; ++i) text += kOperator;
  return text + kCamera;
}

struct BadInput {
  const char* name;
  std::string yaml;
  std::string expected;
};

void PrintTo(const BadInput& input, std::ostream* os) { *os << input.name; }

class TimelineErrors : public testing::TestWithParam<BadInput> {};

TEST_P(TimelineErrors, ReportExactMessage) {
  const BadInput& input = GetParam();
  try {
    // validate too: some problems depend on evaluated values.
    validateTimeline(parseTimeline(input.yaml, "t.yaml"));
    FAIL() << "no error for:\n" << input.yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), input.expected) << input.yaml;
  }
}

const BadInput kBadInputs[] = {
    // Typos get the nearest valid name; unknown names without one list the valid keys.
    {"TopLevelTypo", kBase + "lihgt: {intensity: 2}\n",
     "t.yaml:7:1: error: lihgt: unknown key (did you mean 'light'?)"},
    {"CameraTypo", kHead + kOperator + "camera:\n  positon: [0, 0, 4]\n",
     "t.yaml:6:3: error: camera.positon: unknown key (did you mean 'position'?)"},
    {"UnknownKeyListsValidKeys", withCamera("  zoom: 2"),
     "t.yaml:7:3: error: camera.zoom: unknown key (valid keys: position, look_at, up, fov, roll, path, aperture, "
     "focus_distance, focus)"},
    {"OperatorParameterTypo", withOperator("    - plane_fold: {norml: [1, 0, 0]}"),
     "t.yaml:4:20: error: fractal.operators[0].plane_fold.norml: unknown key (did you mean 'normal'?)"},
    {"UnknownOperator", withOperator("    - plane_fol: {normal: [1, 0, 0]}"),
     "t.yaml:4:7: error: fractal.operators[0]: unknown operator 'plane_fol' (did you mean 'plane_fold'?)"},
    {"UnknownOperatorListsOperators", withOperator("    - mirror: {}"),
     "t.yaml:4:7: error: fractal.operators[0]: unknown operator 'mirror' (expected 'plane_fold', 'rotation', "
     "'box_fold', 'sphere_fold' or 'translate')"},
    {"EnumTypo", kBase + "coloring: {mode: orbit-trap}\n",
     "t.yaml:7:18: error: coloring.mode: expected 'orbit_trap', 'solid', 'origin_trap', 'plane_trap' or "
     "'point_trap', got 'orbit-trap' (did you mean "
     "'orbit_trap'?)"},
    {"AutoTypo", kBase + "render: {max_distance: atuo}\n",
     "t.yaml:7:24: error: render.max_distance: expected a number or 'auto', got 'atuo' (did you mean 'auto'?)"},
    {"OffsetWord", "version: 1\nfractal:\n  offset: positon\n  operators:\n" + kOperator + kCamera,
     "t.yaml:3:11: error: fractal.offset: expected 3 numbers [x, y, z] or 'position', got 'positon' (did you mean "
     "'position'?)"},

    // Wrong types.
    {"NumberGotSequence", withCamera("  fov: [60]"),
     "t.yaml:7:8: error: camera.fov: expected a number, got a sequence"},
    {"NumberGotWord", withCamera("  fov: wide"), "t.yaml:7:8: error: camera.fov: expected a number, got 'wide'"},
    {"NumberGotQuotedString", withCamera("  fov: \"60\""),
     "t.yaml:7:8: error: camera.fov: expected a number, got the string \"60\""},
    {"NumberGotNothing", withCamera("  fov:"), "t.yaml:7:3: error: camera.fov: expected a number, got an empty value"},
    {"TrackWithoutKeys", withCamera("  fov: {keys: []}"),
     "t.yaml:7:15: error: camera.fov.keys: expected at least one key, got an empty sequence"},
    {"IntegerGotFraction", "version: 1\nfractal:\n  iterations: 2.5\n  operators:\n" + kOperator + kCamera,
     "t.yaml:3:15: error: fractal.iterations: expected an integer, got 2.5"},
    {"BoolGotYes", kBase + "ao: {enabled: yes}\n", "t.yaml:7:15: error: ao.enabled: expected true or false, got 'yes'"},
    {"VectorTooShort", kHead + kOperator + "camera:\n  position: [0, 4]\n",
     "t.yaml:6:13: error: camera.position: expected 3 numbers [x, y, z], got 2"},
    {"VectorGotNumber", kHead + kOperator + "camera:\n  position: 4\n",
     "t.yaml:6:13: error: camera.position: expected 3 numbers [x, y, z], got a single number 4"},
    {"VectorElementNotNumber", kHead + kOperator + "camera:\n  position: [0, a, 4]\n",
     "t.yaml:6:17: error: camera.position[1]: expected a number, got 'a'"},
    {"SectionNotAMap", kBase + "light: [1, 2, 3]\n", "t.yaml:7:8: error: light: expected a map, got a sequence"},
    {"OperatorsNotASequence", "version: 1\nfractal:\n  operators: {box_fold: {}}\n" + kCamera,
     "t.yaml:3:14: error: fractal.operators: expected a sequence of operators, got a map"},
    {"OperatorBareName", withOperator("    - box_fold"),
     "t.yaml:4:7: error: fractal.operators[0]: expected a map with one operator name as its key (box_fold: {...}), "
     "got 'box_fold'"},
    {"OperatorParameterNotIndented", withOperator("    - rotation:\n      axis: [0, 0, 1]\n      angle: 15"),
     "t.yaml:5:7: error: fractal.operators[0].axis: 'axis' is a parameter of rotation: indent it under 'rotation'"},
    {"TwoOperatorsInOneItem", withOperator("    - box_fold: {}\n      sphere_fold: {}"),
     "t.yaml:5:7: error: fractal.operators[0]: expected one operator per item, got a second key 'sphere_fold' (start "
     "each operator with its own '- ')"},
    {"MergeKey", kBase + "<<: {a: 1}\n", "t.yaml:7:1: error: <<: unknown key (YAML merge keys are not supported)"},
    {"KeyIsNotAName", kBase + "[a, b]: 1\n", "t.yaml:7:1: error: expected a key name, got a sequence"},

    // Out of range.
    {"FovTooWide", withCamera("  fov: 190"),
     "t.yaml:7:8: error: camera.fov: must be between 0 and 180 (exclusive), got 190"},
    {"FovZero", withCamera("  fov: 0"), "t.yaml:7:8: error: camera.fov: must be between 0 and 180 (exclusive), got 0"},
    {"ResolutionZero", kBase + "output: {resolution: [0, 720]}\n",
     "t.yaml:7:23: error: output.resolution[0]: must be between 1 and 16384, got 0"},
    {"ResolutionOneNumber", kBase + "output: {resolution: [1280]}\n",
     "t.yaml:7:22: error: output.resolution: expected 2 integers [width, height], got 1"},
    {"FpsTooHigh", kBase + "output: {fps: 2000}\n",
     "t.yaml:7:15: error: output.fps: must be greater than 0 and at most 1000, got 2000"},
    {"OverRelaxationBelowOne", kBase + "render: {over_relaxation: 0.8}\n",
     "t.yaml:7:27: error: render.over_relaxation: must be between 1 and 2, got 0.8"},
    {"FramesZero", kBase + "output: {frames: 0}\n",
     "t.yaml:7:18: error: output.frames: must be between 1 and 1000000, got 0"},
    {"DurationNotATime", kBase + "output: {duration: soon}\n",
     "t.yaml:7:20: error: output.duration: expected a time in seconds (8s or 8), got 'soon'"},
    {"DurationNegative", kBase + "output: {duration: -2s}\n",
     "t.yaml:7:20: error: output.duration: must be greater than 0, got -2s"},
    {"DurationUnderOneFrame", kBase + "output: {duration: 0.01s, fps: 24}\n",
     "t.yaml:7:20: error: output.duration: 0.01s at 24 fps is 0 frames (at least 1 is needed)"},
    {"ColourChannelAboveOne", kBase + "light: {color: [1.5, 1, 1]}\n",
     "t.yaml:7:17: error: light.color[0]: must be between 0 and 1, got 1.5"},
    {"NegativeIntensity", kBase + "light: {intensity: -1}\n",
     "t.yaml:7:20: error: light.intensity: must be at least 0, got -1"},
    {"ScaleZero", "version: 1\nfractal:\n  scale: 0\n  operators:\n" + kOperator + kCamera,
     "t.yaml:3:10: error: fractal.scale: must not be zero, got 0"},
    {"AoDirectionsTooMany", kBase + "ao: {directions: 33}\n",
     "t.yaml:7:18: error: ao.directions: must be between 1 and 32, got 33"},
    {"TooManyOperators", manyOperators(33), "t.yaml:4:5: error: fractal.operators: expected 1 to 32 operators, got 33"},
    {"NoOperators", "version: 1\nfractal:\n  operators: []\n" + kCamera,
     "t.yaml:3:14: error: fractal.operators: expected 1 to 32 operators, got 0"},
    {"ZeroNormal", withOperator("    - plane_fold: {normal: [0, 0, 0]}"),
     "t.yaml:4:28: error: fractal.operators[0].plane_fold.normal: must be a non-zero vector, got [0, 0, 0]"},
    {"ZeroLightDirection", kBase + "light: {direction: [0, 0.0, 0]}\n",
     "t.yaml:7:20: error: light.direction: must be a non-zero vector, got [0, 0.0, 0]"},
    {"MinRadiusAboveFixed", withOperator("    - sphere_fold: {min_radius2: 2, fixed_radius2: 1}"),
     "t.yaml:4:52: error: fractal.operators[0].sphere_fold.fixed_radius2: must be at least min_radius2 (2), got 1"},
    {"MinRadiusAboveDefaultFixed", withOperator("    - sphere_fold: {min_radius2: 1.5}"),
     "t.yaml:4:34: error: fractal.operators[0].sphere_fold.min_radius2: must be at most fixed_radius2 (1, the "
     "default), got 1.5"},
    {"MinRadiusZero", withOperator("    - sphere_fold: {min_radius2: 0}"),
     "t.yaml:4:34: error: fractal.operators[0].sphere_fold.min_radius2: must be greater than 0, got 0"},

    // Not finite.
    {"NaN", withCamera("  fov: .nan"), "t.yaml:7:8: error: camera.fov: expected a finite number, got .nan"},
    {"Infinity", kBase + "light: {intensity: .inf}\n",
     "t.yaml:7:20: error: light.intensity: expected a finite number, got .inf"},
    {"NaNInVector", kHead + kOperator + "camera:\n  position: [0, 0, .NaN]\n",
     "t.yaml:6:20: error: camera.position[2]: expected a finite number, got .NaN"},
    {"TooLargeForFloat", withCamera("  roll: 1e39"),
     "t.yaml:7:9: error: camera.roll: expected a number between -3.4e38 and 3.4e38, got 1e39"},

    // YAML itself.
    {"TabIndentation", kHead + kOperator + "camera:\n\tposition: [0, 0, 4]\n",
     "t.yaml:6:10: error: illegal map value (this line is indented with a tab; YAML needs spaces)"},
    // Indentation slips: what is wrong and where the key belongs.
    {"KeyAtTheColumnOfTheDash", kHead + "    - rotation:\n    axis: [0, 0, 1]\n      angle: 15\n" + kCamera,
     "t.yaml:5:5: error: end of map not found ('axis' is indented like the list item above it, line 4: indent it "
     "under 'rotation', deeper than column 7)"},
    {"KeyOneSpaceShortOfTheItem", kHead + "    - rotation:\n     axis: [0, 0, 1]\n     angle: 15\n" + kCamera,
     "t.yaml:5:6: error: end of sequence not found ('axis' is indented like the list item above it, line 4: indent "
     "it under 'rotation', deeper than column 7)"},
    {"KeyDeeperThanItsSibling",
     "version: 1\ncamera:\n  position: [0, 0, 4]\n   fov: 40\n" + kHead.substr(11) + kOperator,
     "t.yaml:4:4: error: end of map not found ('fov' is indented deeper than 'position' above it, line 3, which has "
     "its value already: line it up with 'position', column 3)"},
    {"KeyBetweenTwoMaps", "version: 1\ncamera:\n  position: [0, 0, 4]\n fov: 40\n" + kHead.substr(11) + kOperator,
     "t.yaml:4:2: error: end of map not found ('fov' lines up with no key above it: put it at column 3 beside "
     "'position' or column 1 beside 'camera')"},
    {"UnclosedFlowSequence", kHead + kOperator + "camera:\n  position: [0, 0, 4\n",
     "t.yaml:7:1: error: end of sequence flow not found"},
    {"SecondDocument", kBase + "---\nfoo: 1\n",
     "t.yaml:8:1: error: expected one YAML document, found a second one (after '---')"},
    {"TrailingDocumentSeparator", kBase + "---\n",
     "t.yaml:8:1: error: expected one YAML document, found a second one (after '---')"},
    {"EmptyDocument", "",
     "t.yaml:1:1: error: expected a timeline (a map that starts with 'version: 1'), got an empty "
     "document"},
    {"TopLevelSequence", "- 1\n",
     "t.yaml:1:1: error: expected a timeline (a map that starts with 'version: 1'), got a sequence"},

    // Duplicate keys (yaml-cpp 0.7 would keep both silently).
    {"DuplicateKey", withCamera("  fov: 50\n  fov: 60"),
     "t.yaml:8:3: error: camera.fov: duplicate key 'fov' (first defined at line 7)"},
    {"DuplicateSection", kBase + "camera:\n  position: [0, 0, 5]\n",
     "t.yaml:7:1: error: camera: duplicate key 'camera' (first defined at line 5)"},
    {"DuplicateKeyInFlowMap", kBase + "light: {intensity: 1, intensity: 2}\n",
     "t.yaml:7:23: error: light.intensity: duplicate key 'intensity' (first defined at line 7)"},
    {"DuplicateOperatorName", withOperator("    - box_fold: {}\n      box_fold: {}"),
     "t.yaml:5:7: error: fractal.operators[0].box_fold: duplicate key 'box_fold' (first defined at line 4)"},

    // Missing required keys: located at the map that lacks them.
    {"MissingVersion", "fractal:\n  operators:\n" + kOperator + kCamera,
     "t.yaml:1:1: error: missing required key 'version'"},
    {"MissingCamera", kHead + kOperator, "t.yaml:1:1: error: missing required key 'camera'"},
    {"MissingFractal", "version: 1\n" + kCamera, "t.yaml:1:1: error: missing required key 'fractal'"},
    {"MissingPosition", kHead + kOperator + "camera:\n  fov: 50\n",
     "t.yaml:6:3: error: camera: missing required key 'position'"},
    {"MissingOperators", "version: 1\nfractal:\n  scale: 2\n" + kCamera,
     "t.yaml:3:3: error: fractal: missing required key 'operators'"},
    {"MissingNormal", withOperator("    - plane_fold: {}"),
     "t.yaml:4:19: error: fractal.operators[0].plane_fold: missing required key 'normal'"},
    {"MissingAngleOfEmptyRotation", withOperator("    - rotation: {axis: [0, 0, 1]}"),
     "t.yaml:4:17: error: fractal.operators[0].rotation: missing required key 'angle'"},

    // Version and output length.
    {"UnsupportedVersion", "version: 2\nfractal:\n  operators:\n" + kOperator + kCamera,
     "t.yaml:1:10: error: version: unsupported version 2 (this Fracaleido reads version 1)"},
    {"VersionReadFirst", "fractal:\n  new_thing: 1\n  operators:\n" + kOperator + kCamera + "version: 2\n",
     "t.yaml:7:10: error: version: unsupported version 2 (this Fracaleido reads version 1)"},
    {"VersionNotANumber", "version: one\n" + std::string("fractal:\n  operators:\n") + kOperator + kCamera,
     "t.yaml:1:10: error: version: expected an integer, got 'one'"},
    {"VersionHuge", "version: 1e20\n" + std::string("fractal:\n  operators:\n") + kOperator + kCamera,
     "t.yaml:1:10: error: version: unsupported version 1e20 (this Fracaleido reads version 1)"},
    {"DurationAndFrames", kBase + "output: {duration: 2s, frames: 48}\n",
     "t.yaml:7:32: error: output.frames: give either duration or frames, not both (duration is set at line 7)"},
    {"FramesAndDuration", kBase + "output:\n  frames: 48\n  duration: 2s\n",
     "t.yaml:9:13: error: output.duration: give either duration or frames, not both (frames is set at line 8)"},

    // Problems of evaluated values (found by validate).
    {"CameraAtLookAt", kHead + kOperator + "camera:\n  position: [1, 2, 3]\n  look_at: [1, 2, 3]\n",
     "t.yaml:6:13: error: camera.position: must differ from camera.look_at, both are [1, 2, 3]"},
    {"UpParallelToView", kHead + kOperator + "camera:\n  position: [0, 5, 0]\n",
     "t.yaml:6:3: error: camera.up: must not be parallel to the view direction [0, -1, 0] (from position to look_at), "
     "got [0, 1, 0] (the default)"},
    {"ZeroUp", withCamera("  up: [0, 0, 0]"), "t.yaml:7:7: error: camera.up: must be a non-zero vector, got [0, 0, 0]"},

    // The lens and the shutter.
    {"NegativeAperture", withCamera("  aperture: -0.1"),
     "t.yaml:7:13: error: camera.aperture: must be at least 0, got -0.1"},
    {"FocusDistanceZero", withCamera("  focus_distance: 0"),
     "t.yaml:7:19: error: camera.focus_distance: must be greater than 0, got 0"},
    {"FocusDistanceTypo", withCamera("  focus_distance: atuo"),
     "t.yaml:7:19: error: camera.focus_distance: expected a number or 'auto', got 'atuo' (did you mean 'auto'?)"},
    {"FocusTwice", withCamera("  focus_distance: 2\n  focus: {point: [0, 0, 0]}"),
     "t.yaml:8:10: error: camera.focus: the lens focuses at focus_distance or at focus: {point}, not both: give one"},
    {"FocusTwiceTheOtherWay", withCamera("  focus: {point: [0, 0, 0]}\n  focus_distance: 2"),
     "t.yaml:8:19: error: camera.focus_distance: the lens focuses at focus_distance or at focus: {point}, not both: "
     "give one"},
    {"FocusAndAutoFocusDistance", withCamera("  focus_distance: auto\n  focus: {point: [0, 0, 0]}"),
     "t.yaml:8:10: error: camera.focus: the lens focuses at focus_distance or at focus: {point}, not both: give one"},
    {"FocusWithoutPoint", withCamera("  focus: {}"), "t.yaml:7:10: error: camera.focus: missing required key 'point'"},
    {"FocusBehindTheCamera", withCamera("  focus: {point: [0, 0, 9]}"),
     "t.yaml:7:18: error: camera.focus.point: [0, 0, 9] is not ahead of the camera (depth -5 along the view axis)"},
    {"ShutterAboveOne", kBase + "render: {shutter: 2}\n",
     "t.yaml:7:19: error: render.shutter: must be between 0 and 1, got 2"},

    // The first problem in document order is the one reported.
    {"FirstErrorWins", withCamera("  fov: 190\n  zoom: 2"),
     "t.yaml:7:8: error: camera.fov: must be between 0 and 180 (exclusive), got 190"},
    {"FirstErrorWinsOverLaterDuplicate", kBase + "light: {intensity: -1}\nlight: {}\n",
     "t.yaml:7:20: error: light.intensity: must be at least 0, got -1"},
};

INSTANTIATE_TEST_SUITE_P(BadInputs, TimelineErrors, testing::ValuesIn(kBadInputs),
                         [](const testing::TestParamInfo<BadInput>& param) { return std::string(param.param.name); });

TEST(TimelineErrorsTable, CoversAtLeastThirtyInputs) { EXPECT_GE(std::size(kBadInputs), 30u); }

// Every prefix of a valid file either parses or fails with an InputError, never anything else.
TEST(TimelineErrorsTruncated, EveryPrefixOfAFixtureFailsCleanly) {
  for (const char* name : {"every_key.yaml", "moonflake.yaml"}) {
    std::ifstream in(std::string(FRACALEIDO_TEST_DATA) + "/timeline/fixtures/" + name, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(text.empty()) << name;
    size_t inputErrors = 0;
    for (size_t length = 0; length <= text.size(); ++length) {
      try {
        validateTimeline(parseTimeline(std::string_view(text).substr(0, length), name));
      } catch (const InputError& e) {
        ++inputErrors;
        ASSERT_EQ(std::string(e.what()).rfind(std::string(name) + ":", 0), 0u) << e.what();
      }
    }
    EXPECT_GT(inputErrors, text.size() / 2) << name;  // most prefixes lack a required key
  }
}

TEST(TimelineErrorsInfo, KeyAndLocationAreAvailableSeparately) {
  try {
    parseTimeline(withCamera("  fov: 190"), "shots/a.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, "shots/a.yaml");
    EXPECT_EQ(e.loc().line, 7);
    EXPECT_EQ(e.loc().column, 8);
    EXPECT_EQ(e.key(), "camera.fov");
    EXPECT_EQ(e.message(), "must be between 0 and 180 (exclusive), got 190");
  }
}

}  // namespace
}  // namespace fracaleido::timeline
