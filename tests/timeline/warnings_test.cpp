// What a timeline says that has no effect: keys its colouring mode ignores and keyframes after
// the last frame. Warnings stop nothing; each is asserted whole, with its line and column.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

// Lines 1-5; a test's own lines start at 6.
const std::string kBase = "version: 1\nfractal:\n  operators:\n    - box_fold: {}\ncamera: {position: [0, 0, 4]}\n";

std::vector<std::string> warningsOf(const std::string& lines) {
  std::vector<std::string> texts;
  for (const Warning& warning : parseTimeline(kBase + lines, "t.yaml").warnings) texts.push_back(warning.text());
  return texts;
}

}  // namespace

TEST(Warnings, KeysTheColouringModeIgnores) {
  EXPECT_EQ(warningsOf("coloring: {mode: solid, colors: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], palette_offset: 0.5}\n"),
            (std::vector<std::string>{
                "t.yaml:6:33: warning: coloring.colors: has no effect: mode: solid takes coloring.color",
                "t.yaml:6:84: warning: coloring.palette_offset: has no effect: mode: solid takes coloring.color"}));
  EXPECT_EQ(warningsOf("coloring:\n  mode: point_trap\n  color: [1, 0, 0]\n  plane: {normal: [1, 0, 0]}\n"),
            (std::vector<std::string>{
                "t.yaml:8:10: warning: coloring.color: has no effect: mode: point_trap takes the cosine palette",
                "t.yaml:9:10: warning: coloring.plane: has no effect: mode: point_trap takes the cosine palette"}));
  // A gradient replaces the colours' mix of orbit_trap and the classic traps' cosine palette.
  const std::string gradient = "  gradient: fire\n";
  EXPECT_EQ(warningsOf("coloring:\n  mode: orbit_trap\n  colors: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n" + gradient),
            (std::vector<std::string>{
                "t.yaml:8:11: warning: coloring.colors: has no effect: coloring.gradient replaces the colours' mix"}));
  EXPECT_EQ(
      warningsOf("coloring:\n  mode: origin_trap\n  palette: {a: [0.5, 0.5, 0.5]}\n" + gradient),
      (std::vector<std::string>{
          "t.yaml:8:12: warning: coloring.palette: has no effect: coloring.gradient replaces the cosine palette"}));
  // What each mode uses: no warning.
  EXPECT_TRUE(warningsOf("coloring: {mode: solid, color: [1, 0, 0]}\n").empty());
  EXPECT_TRUE(warningsOf("coloring: {mode: plane_trap, plane: {normal: [0, 0, 1]}, palette_frequency: 2}\n").empty());
  EXPECT_TRUE(warningsOf("coloring: {mode: orbit_trap, colors: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n").empty());
}

TEST(Warnings, KeysAfterTheEnd) {
  // 48 frames at 24 fps: the last, 47, at 1.958 s. A key at frame 60 is never shown.
  EXPECT_EQ(
      warningsOf("output: {fps: 24, frames: 48}\nshading:\n  ambient:\n    keys:\n"
                 "      - {frame: 0, value: 0.2}\n      - {frame: 47, value: 0.3}\n      - {frame: 60, value: 0.5}\n"),
      (std::vector<std::string>{"t.yaml:12:9: warning: shading.ambient.keys[2]: at 2.5 s, after the timeline's end "
                                "(2 s, frames 0-47): it is never shown, only shapes the curve before it"}));
  // Keys before 0 shape the start, as documented: no warning; nor a key at the end (2 s), the
  // usual last key of a move or a loop.
  EXPECT_TRUE(warningsOf("output: {fps: 24, frames: 48}\nshading:\n  ambient: {keys: [{time: -1s, value: 0.2}, "
                         "{time: 2s, value: 0.3}]}\n")
                  .empty());
}

}  // namespace fracaleido::timeline
