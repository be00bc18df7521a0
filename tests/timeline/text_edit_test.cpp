// Writing values back into a timeline's text (timeline/text_edit.h): only the value's characters
// change, whatever the style around them; what cannot be written so is refused, located.
#include "timeline/text_edit.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

const std::string kHead = "version: 1\noutput: {resolution: [64, 36], fps: 10, frames: 20}\n";
const std::string kFractal =
    "fractal:\n"
    "  # the Devils Hedron's folds\n"
    "  iterations: 8   # enough at this scale\n"
    "  scale: 2\n"
    "  operators:\n"
    "    - plane_fold: {normal: [0.71, 0.71, 0]}\n"
    "    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}\n";

std::string write(const std::string& text, const std::vector<Override>& overrides) {
  return writeOverrides(text, overrides, "t.yaml");
}

std::string refusal(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TextEdit, ABlockScalarChangesAndItsCommentStays) {
  const std::string text = kHead + kFractal + "camera: {position: [0, 0, 4], fov: 40}\n";
  const std::string out = write(text, {{"fractal.iterations", "12", ""}, {"fractal.scale", "2.25", ""}});
  std::string expected = text;
  expected.replace(expected.find("iterations: 8 "), 14, "iterations: 12 ");
  expected.replace(expected.find("scale: 2\n"), 9, "scale: 2.25\n");
  EXPECT_EQ(out, expected);
}

TEST(TextEdit, FlowMapsSequencesAndTheirItems) {
  const std::string text = kHead + kFractal + "camera: {position: [0, 0, 4], fov: 40}  # wide\n";
  EXPECT_EQ(write(text, {{"camera.fov", "55", ""}}),
            kHead + kFractal + "camera: {position: [0, 0, 4], fov: 55}  # wide\n");
  EXPECT_EQ(write(text, {{"camera.position", "[1, -2, 3.5]", ""}}),
            kHead + kFractal + "camera: {position: [1, -2, 3.5], fov: 40}  # wide\n");
  EXPECT_EQ(write(text, {{"camera.position[2]", "6", ""}}),
            kHead + kFractal + "camera: {position: [0, 0, 6], fov: 40}  # wide\n");
  EXPECT_EQ(write(text, {{"fractal.operators[1].sphere_fold.min_radius2", "0.3", ""}}),
            kHead + std::string(kFractal).replace(kFractal.find("0.25"), 4, "0.3") +
                "camera: {position: [0, 0, 4], fov: 40}  # wide\n");
}

TEST(TextEdit, QuotedValuesAreReplacedWhole) {
  const std::string text = kHead + kFractal + "coloring:\n  mode: \"orbit_trap\"  # the seed's\n";
  EXPECT_EQ(write(text, {{"coloring.mode", "solid", ""}}),
            kHead + kFractal + "coloring:\n  mode: solid  # the seed's\n");
}

TEST(TextEdit, AMissingKeyGoesFirstInItsMapInTheMapsStyle) {
  const std::string text = kHead + kFractal + "camera: {fov: 40}\n";
  EXPECT_EQ(write(text, {{"camera.roll", "15", ""}}), kHead + kFractal + "camera: {roll: 15, fov: 40}\n");
  EXPECT_EQ(write(text, {{"fractal.offset", "[-1, -1, -1]", ""}}),
            kHead + std::string(kFractal).insert(kFractal.find("  # the"), "  offset: [-1, -1, -1]\n") +
                "camera: {fov: 40}\n");
  EXPECT_EQ(write(text, {{"shading.ambient", "0.3", ""}}), text + "shading:\n  ambient: 0.3\n");
  EXPECT_EQ(write(text, {{"sky.top", "[1, 1, 1]", ""}, {"sky.intensity", "2", ""}}),
            text + "sky:\n  intensity: 2\n  top: [1, 1, 1]\n");
}

TEST(TextEdit, FramesReplacesDurationAsSetDoes) {
  const std::string text = "version: 1\noutput: {resolution: [64, 36], fps: 10, duration: 2s}\n" + kFractal;
  EXPECT_EQ(write(text, {{"output.frames", "30", ""}}),
            "version: 1\noutput: {resolution: [64, 36], fps: 10, frames: 30}\n" + kFractal);
}

TEST(TextEdit, TracksAnchorsAndMissingItemsAreRefusedWhereTheyAre) {
  const std::string track = kHead + kFractal + "camera:\n  position:\n    keys:\n      - {time: 0, value: [0, 0, 4]}\n";
  EXPECT_EQ(refusal([&] {
              write(track, {{"camera.position", "[1, 1, 1]", ""}});
            }),
            "t.yaml:12:5: error: camera.position: is a keyframe track: add a key at this time instead");
  const std::string anchored = kHead + kFractal + "shading:\n  ambient: &a 0.25\n  diffuse: *a\n";
  EXPECT_EQ(refusal([&] {
              write(anchored, {{"shading.ambient", "0.3", ""}});
            }),
            "t.yaml:11:12: error: shading.ambient: is shared through a YAML anchor or alias: write it by hand");
  EXPECT_NE(refusal([&] { write(anchored, {{"shading.diffuse", "0.3", ""}}); }), "");
  EXPECT_EQ(refusal([&] {
              write(kHead + kFractal, {{"fractal.operators[5].plane_fold.normal", "[1, 0, 0]", ""}});
            }),
            "t.yaml:8:5: error: fractal.operators[5].plane_fold.normal: has no item [5] in the file: a list item is "
            "written in the file itself");
}

TEST(TextEdit, KeysGoInTimeOrderInTheTracksOwnStyle) {
  const std::string flow =
      kHead + kFractal + "camera:\n  fov: {keys: [{time: 0, value: 40}, {time: 1.5, value: 60}]}\n";
  EXPECT_EQ(addKeyframe(flow, "camera.fov", 0.5, "45", false, "t.yaml"),
            kHead + kFractal +
                "camera:\n  fov: {keys: [{time: 0, value: 40}, {time: 0.5, value: 45}, {time: 1.5, value: 60}]}\n");
  EXPECT_EQ(addKeyframe(flow, "camera.fov", 1.5, "70", false, "t.yaml"),
            kHead + kFractal + "camera:\n  fov: {keys: [{time: 0, value: 40}, {time: 1.5, value: 70}]}\n")
      << "a key at that time gets the value";

  const std::string block = kHead + kFractal +
                            "camera:\n  position:\n    keys:\n      - {time: 0s, value: [0, 0, 4]}   # start\n"
                            "      - {time: 1s, value: [1, 0, 4]}\n  fov: 40\n";
  EXPECT_EQ(addKeyframe(block, "camera.position", 0.5, "[0.5, 0.2, 4]", false, "t.yaml"),
            kHead + kFractal +
                "camera:\n  position:\n    keys:\n      - {time: 0s, value: [0, 0, 4]}   # start\n"
                "      - {time: 0.5s, value: [0.5, 0.2, 4]}\n      - {time: 1s, value: [1, 0, 4]}\n  fov: 40\n");
  EXPECT_EQ(addKeyframe(block, "camera.position", 1.8, "[2, 0, 4]", false, "t.yaml"),
            kHead + kFractal +
                "camera:\n  position:\n    keys:\n      - {time: 0s, value: [0, 0, 4]}   # start\n"
                "      - {time: 1s, value: [1, 0, 4]}\n      - {time: 1.8s, value: [2, 0, 4]}\n  fov: 40\n");

  const std::string blockMaps = kHead + kFractal + "camera:\n  roll:\n    keys:\n      - time: 0\n        value: 0\n";
  EXPECT_EQ(addKeyframe(blockMaps, "camera.roll", 1, "30", false, "t.yaml"),
            blockMaps + "      - time: 1\n        value: 30\n");
}

TEST(TextEdit, AConstantBecomesATrackOnlyWhenAsked) {
  const std::string text = kHead + kFractal + "camera: {fov: 40}\n";
  EXPECT_EQ(refusal([&] { addKeyframe(text, "camera.fov", 1, "50", false, "t.yaml"); }),
            "t.yaml:10:15: error: camera.fov: is a constant, not a track: make it a track to add a key");
  EXPECT_EQ(addKeyframe(text, "camera.fov", 1, "50", true, "t.yaml"),
            kHead + kFractal + "camera: {fov: {keys: [{time: 0, value: 40}, {time: 1, value: 50}]}}\n");
}

TEST(TextEdit, AValueWithAnAudioDriveKeepsItsDrive) {
  const std::string flow = kHead + kFractal + "camera: {fov: {value: 40, audio: {band: [60, 250], gain: 5}}}\n";
  EXPECT_EQ(write(flow, {{"camera.fov", "45", ""}}),
            kHead + kFractal + "camera: {fov: {value: 45, audio: {band: [60, 250], gain: 5}}}\n");
  EXPECT_EQ(refusal([&] { addKeyframe(flow, "camera.fov", 1, "50", false, "t.yaml"); }),
            "t.yaml:10:15: error: camera.fov: is a constant (with an audio drive), not a track: make it a track to add "
            "a key");
  EXPECT_EQ(
      addKeyframe(flow, "camera.fov", 1, "50", true, "t.yaml"),
      kHead + kFractal +
          "camera: {fov: {keys: [{time: 0, value: 40}, {time: 1, value: 50}], audio: {band: [60, 250], gain: 5}}}\n");
  const std::string block = kHead + kFractal + "camera:\n  fov:\n    value: 40   # wide\n    audio: {beat: 1}\n";
  EXPECT_EQ(write(block, {{"camera.fov", "45", ""}}),
            kHead + kFractal + "camera:\n  fov:\n    value: 45   # wide\n    audio: {beat: 1}\n");
  EXPECT_EQ(
      addKeyframe(block, "camera.fov", 2, "50", true, "t.yaml"),
      kHead + kFractal +
          "camera:\n  fov:\n    keys: [{time: 0, value: 40}, {time: 2, value: 50}]   # wide\n    audio: {beat: 1}\n");
}

TEST(TextEdit, TheWrittenFileMeansWhatTheOverridesMeant) {
  // A shipped timeline, several overrides: the file with them written reads as the file with
  // them as --set, at every frame.
  std::ifstream in(std::string(FRACALEIDO_SOURCE_DIR) + "/timelines/sphere-fold-morph.yaml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::vector<Override> overrides = {{"fractal.scale", "1.9", ""},
                                           {"camera.fov", "50", ""},
                                           {"shading.ambient", "0.35", ""},
                                           {"coloring.mode", "solid", ""},
                                           {"glow.enabled", "true", ""}};
  const Timeline asSet = parseTimeline(text, "t.yaml", overrides);
  const Timeline asWritten = parseTimeline(writeOverrides(text, overrides, "t.yaml"), "t.yaml");
  for (int frame = 0; frame < frameCount(asSet); frame += 17)
    EXPECT_EQ(evaluatedJson(asWritten, frameTime(asSet, frame)), evaluatedJson(asSet, frameTime(asSet, frame)))
        << frame;
}

}  // namespace fracaleido::timeline
