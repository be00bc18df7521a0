// Bad keyframe tracks: each case asserts the whole message, "PATH:LINE:COL: error: KEY: message".
// The cases add one line to a small timeline (line 7 in the camera map, or a section after it):
//   1 version: 1
//   2 fractal:
//   3   operators:
//   4     - box_fold: {}
//   5 camera:
//   6   position: [0, 0, 4]      (or the position track under test)
#include <string>

#include <gtest/gtest.h>

#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

const std::string kHead = "version: 1\nfractal:\n  operators:\n    - box_fold: {}\ncamera:\n";
const std::string kBase = kHead + "  position: [0, 0, 4]\n";

std::string withCamera(const std::string& line) { return kBase + line + "\n"; }
std::string withPosition(const std::string& line) { return kHead + line + "\n"; }

struct BadTrack {
  const char* name;
  std::string yaml;
  std::string expected;
};

void PrintTo(const BadTrack& input, std::ostream* os) { *os << input.name; }

class TrackErrors : public testing::TestWithParam<BadTrack> {};

TEST_P(TrackErrors, ReportExactMessage) {
  const BadTrack& input = GetParam();
  try {
    validateTimeline(parseTimeline(input.yaml, "t.yaml"));
    FAIL() << "no error for:\n" << input.yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), input.expected) << input.yaml;
  }
}

const BadTrack kBadTracks[] = {
    {"KeysOutOfOrder", withCamera("  fov: {keys: [{time: 2, value: 50}, {time: 1s, value: 60}]}"),
     "t.yaml:7:45: error: camera.fov.keys[1].time: must be later than keys[0] at 2 s (keys go in time order), got 1 s"},
    {"KeysAtTheSameTime", withCamera("  fov: {keys: [{time: 1, value: 50}, {frame: 30, value: 60}]}"),
     "t.yaml:7:46: error: camera.fov.keys[1].frame: keys[0] is already at 1 s (each key needs its own time)"},
    {"EmptyKeys", withCamera("  fov: {keys: []}"),
     "t.yaml:7:15: error: camera.fov.keys: expected at least one key, got an empty sequence"},
    {"KeysNotASequence", withCamera("  fov: {keys: {time: 1, value: 2}}"),
     "t.yaml:7:15: error: camera.fov.keys: expected a sequence of keys, got a map"},
    {"KeyNotAMap", withCamera("  fov: {keys: [50]}"),
     "t.yaml:7:16: error: camera.fov.keys[0]: expected a key {time: 2s, value: ...}, got 50"},
    {"MissingKeys", withCamera("  fov: {interpolation: linear}"),
     "t.yaml:7:8: error: camera.fov: missing required key 'keys'"},
    {"KeysTypo", withCamera("  fov: {kyes: [{time: 0, value: 50}]}"),
     "t.yaml:7:9: error: camera.fov.kyes: unknown key (did you mean 'keys'?)"},
    {"MissingTime", withCamera("  fov: {keys: [{value: 50}]}"),
     "t.yaml:7:16: error: camera.fov.keys[0]: missing required key 'time' (or 'frame')"},
    {"MissingValue", withCamera("  fov: {keys: [{time: 0}]}"),
     "t.yaml:7:16: error: camera.fov.keys[0]: missing required key 'value'"},
    {"TimeAndFrame", withCamera("  fov: {keys: [{time: 0, frame: 0, value: 50}]}"),
     "t.yaml:7:33: error: camera.fov.keys[0].frame: give either time or frame, not both (time is set at line 7)"},
    {"TimeNotATime", withCamera("  fov: {keys: [{time: soon, value: 50}]}"),
     "t.yaml:7:23: error: camera.fov.keys[0].time: expected a time in seconds (2.5s or 2.5), got 'soon'"},
    {"FrameNotAnInteger", withCamera("  fov: {keys: [{frame: 1.5, value: 50}]}"),
     "t.yaml:7:24: error: camera.fov.keys[0].frame: expected an integer, got 1.5"},
    {"KeyValueOutOfRange", withCamera("  fov: {keys: [{time: 0, value: 50}, {time: 1, value: 190}]}"),
     "t.yaml:7:55: error: camera.fov.keys[1].value: must be between 0 and 180 (exclusive), got 190"},
    {"KeyValueWrongType", withPosition("  position: {keys: [{time: 0, value: 4}]}"),
     "t.yaml:6:38: error: camera.position.keys[0].value: expected 3 numbers [x, y, z], got a single number 4"},
    {"UnknownInterpolation", withCamera("  roll: {interpolation: cubic_spline, keys: [{time: 0, value: 0}]}"),
     "t.yaml:7:25: error: camera.roll.interpolation: expected 'step', 'linear', 'smooth', 'bezier', 'catmull_rom' or "
     "'monotone', got 'cubic_spline'"},
    {"UnknownInterpolationInKey", withCamera("  roll: {keys: [{time: 0, value: 0, interpolation: catmullrom}]}"),
     "t.yaml:7:52: error: camera.roll.keys[0].interpolation: expected 'step', 'linear', 'smooth', 'bezier', "
     "'catmull_rom' or 'monotone', got 'catmullrom' (did you mean 'catmull_rom'?)"},
    {"UnknownEase", withCamera("  roll: {keys: [{time: 0, value: 0, ease: in_out_cubc}]}"),
     "t.yaml:7:43: error: camera.roll.keys[0].ease: unknown ease 'in_out_cubc' (did you mean 'in_out_cubic'?)"},
    {"UnknownEaseNoSuggestion", withCamera("  roll: {keys: [{time: 0, value: 0, ease: wobbly}]}"),
     "t.yaml:7:43: error: camera.roll.keys[0].ease: unknown ease 'wobbly' (expected none, or in_, out_ or in_out_ "
     "followed by sine, quad, cubic, quart, quint, expo, circ, back, bounce or elastic)"},
    {"UnknownExtrapolation", withCamera("  roll: {extrapolate: repeat, keys: [{time: 0, value: 0}]}"),
     "t.yaml:7:23: error: camera.roll.extrapolate: expected 'hold', 'linear' or 'loop', got 'repeat'"},
    {"LoopWithOneKey", withCamera("  roll: {extrapolate: loop, keys: [{time: 0, value: 0}]}"),
     "t.yaml:7:23: error: camera.roll.extrapolate: loop needs at least 2 keys (a period runs from the first key to the "
     "last)"},
    {"LogSpaceNegative", withCamera("  roll: {space: log, keys: [{time: 0, value: 1}, {time: 1, value: -1}]}"),
     "t.yaml:7:67: error: camera.roll.keys[1].value: must be greater than 0 with space: log, got -1"},
    {"LogSpaceOnPosition", withPosition("  position: {space: log, keys: [{time: 0, value: [1, 1, 1]}]}"),
     "t.yaml:6:21: error: camera.position.space: log applies to numbers and vectors only (camera positions follow a "
     "path in space)"},
    {"LogSpaceOnFov", withCamera("  fov: {space: log, keys: [{time: 0, value: 50}]}"),
     "t.yaml:7:16: error: camera.fov.space: log applies to numbers and vectors only (fov is always interpolated in "
     "log(tan(fov/2)))"},
    {"HandlesOnLinear",
     withCamera("  roll: {keys: [{time: 0, value: 0, handles: {out: [0.3, 1]}}, {time: 1, value: 1}]}"),
     "t.yaml:7:52: error: camera.roll.keys[0].handles.out: only bezier segments use handles, and keys[0] starts a "
     "linear segment"},
    {"InHandleOnFirstKey",
     withCamera(
         "  roll: {interpolation: bezier, keys: [{time: 0, value: 0, handles: {in: [-0.3, 1]}}, {time: 1, value: 1}]}"),
     "t.yaml:7:74: error: camera.roll.keys[0].handles.in: the first key ends no segment, so its in handle has no use"},
    {"OutHandleOnLastKey",
     withCamera(
         "  roll: {interpolation: bezier, keys: [{time: 0, value: 0}, {time: 1, value: 1, handles: {out: [0.3, 1]}}]}"),
     "t.yaml:7:96: error: camera.roll.keys[1].handles.out: the last key starts no segment, so its out handle has no "
     "use"},
    {"OutHandleBackInTime",
     withCamera("  roll: {interpolation: bezier, keys: [{time: 0, value: 0, handles: {out: [-0.3, 1]}}, {time: 1, "
                "value: 1}]}"),
     "t.yaml:7:76: error: camera.roll.keys[0].handles.out[0]: an out handle points forward in time: must be at least "
     "0, got -0.3"},
    {"HandleWrongShape",
     withCamera(
         "  roll: {interpolation: bezier, keys: [{time: 0, value: 0, handles: {out: [0.3]}}, {time: 1, value: 1}]}"),
     "t.yaml:7:75: error: camera.roll.keys[0].handles.out: expected [dt, dv], got 1"},
    {"VectorHandleNeedsVector",
     withPosition("  position: {interpolation: bezier, keys: [{time: 0, value: [0, 0, 4], handles: {out: [0.3, 1]}}, "
                  "{time: 1, value: [0, 1, 4]}]}"),
     "t.yaml:6:93: error: camera.position.keys[0].handles.out[1]: expected 3 numbers [x, y, z], got a single number 1"},
    {"FovHandleOutOfRange",
     withCamera("  fov: {interpolation: bezier, keys: [{time: 0, value: 170, handles: {out: [0.3, 20]}}, {time: 1, "
                "value: 60}]}"),
     "t.yaml:7:76: error: camera.fov.keys[0].handles.out: the handle ends at fov 190, outside 0 to 180 (exclusive)"},
    {"PathWithoutTrack", withCamera("  path: {speed: constant}"),
     "t.yaml:7:9: error: camera.path: speed: constant needs camera.position to be a keyframe track with at least 2 "
     "keys"},
    {"PathEaseWithoutConstant", withCamera("  path: {ease: in_out_sine}"),
     "t.yaml:7:16: error: camera.path.ease: an ease along the path needs speed: constant"},
    {"PathSpeedTypo", withCamera("  path: {speed: constnat}"),
     "t.yaml:7:17: error: camera.path.speed: expected 'keys' or 'constant', got 'constnat' (did you mean 'constant'?)"},
    {"OppositeDirections",
     kBase + "light: {direction: {keys: [{time: 0, value: [1, 0, 0]}, {time: 1, value: [-2, 0, 0]}]}}\n",
     "t.yaml:7:74: error: light.direction.keys[1].value: points the opposite way to keys[0] (180 degrees apart): the "
     "turn between them has no direction; add a key in between"},
    {"BezierDirection", kBase + "light: {direction: {interpolation: bezier, keys: [{time: 0, value: [1, 0, 0]}]}}\n",
     "t.yaml:7:36: error: light.direction.interpolation: bezier is not available for directions (they turn on the unit "
     "sphere): use linear, smooth, catmull_rom or monotone"},
    {"BezierDirectionInKey",
     kBase + "light: {direction: {keys: [{time: 0, value: [1, 0, 0], interpolation: bezier}]}}\n",
     "t.yaml:7:71: error: light.direction.keys[0].interpolation: bezier is not available for directions (they turn on "
     "the unit sphere): use linear, smooth, catmull_rom or monotone"},
    {"ZeroDirectionKey", kBase + "light: {direction: {keys: [{time: 0, value: [0, 0, 0]}]}}\n",
     "t.yaml:7:45: error: light.direction.keys[0].value: must be a non-zero vector, got [0, 0, 0]"},
    {"ColourKeyAboveOne", kBase + "light: {color: {keys: [{time: 0, value: [1, 1.2, 1]}]}}\n",
     "t.yaml:7:45: error: light.color.keys[0].value[1]: must be between 0 and 1, got 1.2"},
    {"IntegerTrackKeyOutOfRange", kBase + "render: {max_steps: {keys: [{time: 0, value: 0}]}}\n",
     "t.yaml:7:46: error: render.max_steps.keys[0].value: must be between 1 and 100000, got 0"},
    {"IntegerTrackKeyFraction", kBase + "render: {samples: {keys: [{time: 0, value: 2.5}]}}\n",
     "t.yaml:7:44: error: render.samples.keys[0].value: expected an integer, got 2.5"},
};

INSTANTIATE_TEST_SUITE_P(BadTracks, TrackErrors, testing::ValuesIn(kBadTracks),
                         [](const testing::TestParamInfo<BadTrack>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace fracaleido::timeline
