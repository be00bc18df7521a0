// The sweep file parser: what it reads, and the exact message of each kind of mistake.
#include <gtest/gtest.h>

#include "error_capture.h"
#include "timeline/sweep_file.h"

namespace fracaleido::timeline {
namespace {

using testing::errorOf;

SweepFile parse(const std::string& text) { return parseSweepFile(text, "S.yaml", "sweeps"); }

std::string errorIn(const std::string& text) {
  return errorOf([&] { parse(text); });
}

constexpr const char* kAxes = "axes:\n  - {param: fractal.scale, values: [1.8, 2.0]}\n";

TEST(SweepFile, ReadsTheIssueExample) {
  const SweepFile sweep = parse(
      "timeline: ../devils-hedron.yaml\n"
      "time: 1.5s\n"
      "mode: product\n"
      "axes:\n"
      "  - {param: fractal.scale, values: [1.8, 2.0, 2.2]}\n"
      "  - {param: \"fractal.operators[3].sphere_fold.min_radius2\", range: {from: 0.1, to: 0.4, steps: 2}}\n"
      "output: {resolution: [320, 180], samples: 2}\n");
  EXPECT_EQ(sweep.timeline, std::filesystem::path("sweeps/../devils-hedron.yaml"));
  EXPECT_EQ(sweep.timelineLoc.toString(), "S.yaml:1:11");
  EXPECT_DOUBLE_EQ(sweep.timeSeconds, 1.5);
  EXPECT_FALSE(sweep.frames);
  EXPECT_EQ(sweep.mode, SweepMode::Product);
  ASSERT_EQ(sweep.axes.size(), 2u);
  EXPECT_EQ(sweep.axes[0].param, "fractal.scale");
  EXPECT_EQ(sweep.axes[0].key, "axes[0]");
  EXPECT_EQ(sweep.axes[0].values, (std::vector<SweepValue>{{1.8}, {2.0}, {2.2}}));
  EXPECT_EQ(sweep.axes[1].param, "fractal.operators[3].sphere_fold.min_radius2");
  ASSERT_TRUE(sweep.axes[1].range);
  EXPECT_EQ(sweep.axes[1].range->from, SweepValue{0.1});
  EXPECT_EQ(sweep.axes[1].range->to, SweepValue{0.4});
  EXPECT_EQ(sweep.axes[1].range->steps, 2);
  EXPECT_FALSE(sweep.axes[1].range->log);
  EXPECT_EQ(sweep.axes[1].loc.toString(), "S.yaml:6:5");
  EXPECT_EQ(*sweep.resolution, glm::ivec2(320, 180));
  EXPECT_EQ(*sweep.samples, 2);
}

TEST(SweepFile, DefaultsAndClipsAndVectors) {
  const SweepFile still = parse(std::string("timeline: /abs/t.yaml\n") + kAxes);
  EXPECT_EQ(still.timeline, std::filesystem::path("/abs/t.yaml"));
  EXPECT_EQ(still.timeSeconds, 0.0);
  EXPECT_EQ(still.mode, SweepMode::Product);
  EXPECT_FALSE(still.resolution);

  const SweepFile clip = parse(
      "timeline: t.yaml\nframe_range: 3-47\nmode: random\ncount: 5\nseed: 42\n"
      "axes:\n  - {param: light.direction, values: [[1, 0, 0], [0, 1, 0]]}\n"
      "  - {param: camera.position, range: {from: [1, 1, 4], to: [1, 1, 8], log: true}}\n");
  ASSERT_TRUE(clip.frames);
  EXPECT_EQ(clip.frames->first, 3);
  EXPECT_EQ(clip.frames->last, 47);
  EXPECT_EQ(clip.mode, SweepMode::Random);
  EXPECT_EQ(clip.count, 5);
  EXPECT_EQ(clip.seed, 42u);
  EXPECT_EQ(clip.axes[0].components(), 3u);
  EXPECT_EQ(clip.axes[0].values[1], (SweepValue{0, 1, 0}));
  EXPECT_EQ(clip.axes[1].range->steps, 0) << "random mode needs no steps";
  EXPECT_TRUE(clip.axes[1].range->log);

  EXPECT_EQ(parse(std::string("timeline: t.yaml\nframe_range: 12\n") + kAxes).frames->last, 12);
}

TEST(SweepFile, LocatedErrors) {
  const std::string t = "timeline: t.yaml\n";
  EXPECT_EQ(errorIn(kAxes), "S.yaml:1:1: error: missing required key 'timeline'");
  EXPECT_EQ(errorIn(t), "S.yaml:1:1: error: missing required key 'axes'");
  EXPECT_EQ(errorIn(t + "axis: []\n"), "S.yaml:2:1: error: axis: unknown key (did you mean 'axes'?)");
  EXPECT_EQ(errorIn(t + "mode: prodcut\n" + kAxes),
            "S.yaml:2:7: error: mode: expected 'product', 'zip' or 'random', got 'prodcut' (did you mean 'product'?)");
  EXPECT_EQ(errorIn(t + "axes: []\n"),
            "S.yaml:2:7: error: axes: expected a non-empty sequence of axes, got a sequence");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: fractal.scale}\n"),
            "S.yaml:3:5: error: axes[0]: missing required key 'values' (or 'range')");
  EXPECT_EQ(errorIn(t + "axes:\n  - {values: [1]}\n"), "S.yaml:3:5: error: axes[0]: missing required key 'param'");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, valus: [1]}\n"),
            "S.yaml:3:16: error: axes[0].valus: unknown key (did you mean 'values'?)");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, values: [1], range: {from: 1, to: 2, steps: 2}}\n"),
            "S.yaml:3:36: error: axes[0].range: give values or range, not both (values is set at line 3)");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, values: [[1, 0, 0], [1, 0]]}\n"),
            "S.yaml:3:36: error: axes[0].values[1]: expected 3 numbers like axes[0].values[0], got 2 numbers");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, values: [1, [1, 0]]}\n"),
            "S.yaml:3:28: error: axes[0].values[1]: expected a number like axes[0].values[0], got 2 numbers");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, values: [1, x]}\n"),
            "S.yaml:3:28: error: axes[0].values[1]: expected a number, got 'x'");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, range: {from: 1, to: 2, steps: 0}}\n"),
            "S.yaml:3:47: error: axes[0].range.steps: must be between 1 and 100000, got 0");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, range: {from: 1, to: 2}}\n"),
            "S.yaml:3:5: error: axes[0].range: missing required key 'steps' (mode product takes steps values from the "
            "range)");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, range: {to: 2, steps: 2}}\n"),
            "S.yaml:3:23: error: axes[0].range: missing required key 'from'");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, range: {from: [1, 2, 3], to: 2, steps: 2}}\n"),
            "S.yaml:3:45: error: axes[0].range.to: expected 3 numbers like axes[0].range.from, got 2");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, range: {from: 0, to: 2, steps: 3, log: true}}\n"),
            "S.yaml:3:30: error: axes[0].range.from: log: true needs values greater than 0, got 0");
  EXPECT_EQ(errorIn(t + "axes:\n  - {param: a, values: [1]}\n  - {param: a, values: [2]}\n"),
            "S.yaml:4:5: error: axes[1]: param 'a' is already swept by axes[0]");
  EXPECT_EQ(
      errorIn(
          t +
          "mode: zip\naxes:\n  - {param: a, values: [1, 2, 3]}\n  - {param: b, range: {from: 0, to: 1, steps: 2}}\n"),
      "S.yaml:5:5: error: axes[1]: mode zip pairs the axes' values, so every axis needs as many as axes[0] (3); this "
      "one has 2");
  EXPECT_EQ(errorIn(t + "mode: random\n" + kAxes),
            "S.yaml:1:1: error: missing required key 'count' (mode: random draws count variants)");
  EXPECT_EQ(errorIn(t + "count: 3\n" + kAxes),
            "S.yaml:2:8: error: count: count is for mode: random; mode product makes its variants from the axes");
  EXPECT_EQ(errorIn(t + "mode: random\ncount: 3\nseed: -1\n" + kAxes),
            "S.yaml:4:7: error: seed: must be between 0 and 2^53, got -1");
  EXPECT_EQ(errorIn(t + "time: 1s\nframe_range: 0-4\n" + kAxes),
            "S.yaml:3:14: error: frame_range: give either time or frame_range, not both (time is set at line 2)");
  EXPECT_EQ(errorIn(t + "time: -1s\n" + kAxes),
            "S.yaml:2:7: error: time: expected seconds such as 2.5s or 2.5 (not negative), got '-1s'");
  EXPECT_EQ(errorIn(t + "frame_range: 5-2\n" + kAxes),
            "S.yaml:2:14: error: frame_range: the last frame (2) is before the first (5)");
  EXPECT_EQ(errorIn(t + "frame_range: 0..4\n" + kAxes),
            "S.yaml:2:14: error: frame_range: expected FIRST-LAST frames such as 0-47, got '0..4'");
  EXPECT_EQ(errorIn(t + "output: {resolution: [0, 10]}\n" + kAxes).substr(0, 44),
            "S.yaml:2:23: error: output.resolution[0]: mu");
  EXPECT_EQ(
      errorIn(t + "axes:\n  - {param: a, range: {from: 1, to: 2, steps: 1000}}\n  - {param: b, range: {from: 1, to: "
                  "2, steps: 1000}}\n"),
      "S.yaml:3:3: error: axes: the product of the axes gives 1000000 variants (at most 100000)");
  EXPECT_EQ(errorIn(""), "S.yaml:1:1: error: expected a sweep (a map with timeline and axes), got an empty document");
  EXPECT_EQ(errorIn("axes: [\n"), errorIn("axes: [\n"));  // a YAML syntax error is located too
  EXPECT_EQ(errorIn("axes: [\n").substr(0, 9), "S.yaml:2:");
}

TEST(SweepFile, MissingFile) {
  EXPECT_EQ(errorOf([] { loadSweepFile("/nonexistent/s.yaml"); }),
            "/nonexistent/s.yaml: error: cannot read file: No such file or directory");
}

}  // namespace
}  // namespace fracaleido::timeline
