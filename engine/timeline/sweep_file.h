#pragma once
// A sweep file (docs/sweeps.md): which timeline, when (a still or a clip per variant), how the
// variants are formed (product, zip, random) and the axes, each a value path of the timeline
// (the names `eval` and `--set` use) with its values or a range. Read here, beside the timeline
// parser, because it is YAML too: yaml-cpp stays inside engine/timeline, and its errors have
// the same form ("S.yaml:7:5: error: axes[1].range.steps: must be between 1 and 100000, got 0").
//
// Only the sweep file itself is checked here; whether each axis names a value of the timeline
// is known once the variants are applied to it (job/sweep_job.h).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "core/errors.h"

namespace fracaleido::timeline {

enum class SweepMode { Product, Zip, Random };

// One swept value: a number (one component) or a vector's components.
using SweepValue = std::vector<double>;

// `range: {from, to, steps, log}`: `steps` values from `from` to `to` inclusive (steps 1 gives
// `from`); linear, or evenly spaced in log(value) with log: true. A vector range interpolates
// each component with the same fraction.
struct SweepRange {
  SweepValue from;
  SweepValue to;
  int steps = 0;  // 0 in random mode, which draws within from..to instead
  bool log = false;
};

struct SweepAxis {
  std::string param;                // "fractal.operators[3].sphere_fold.min_radius2"
  FileLoc loc;                      // the axis (its item in `axes`)
  std::string key;                  // "axes[1]", for messages
  std::vector<SweepValue> values;   // `values:`, in order; empty for a range
  std::optional<SweepRange> range;  // exactly one of values / range

  size_t components() const { return range ? range->from.size() : values.front().size(); }
  // How many values product and zip take from it (a random draw ignores this).
  size_t valueCount() const { return range ? static_cast<size_t>(range->steps) : values.size(); }
};

// `frame_range: 0-47`: a clip per variant, frames first..last of the timeline.
struct SweepFrameRange {
  int first = 0;
  int last = 0;
  FileLoc loc;
};

inline constexpr int kMaxSweepVariants = 100'000;

struct SweepFile {
  std::string displayPath;         // as given; starts every message
  std::filesystem::path timeline;  // resolved against the sweep file's folder
  FileLoc timelineLoc;
  double timeSeconds = 0;                 // a still per variant (default 0s) ...
  std::optional<SweepFrameRange> frames;  // ... or a clip per variant
  SweepMode mode = SweepMode::Product;
  int count = 0;           // random: how many variants
  std::uint64_t seed = 0;  // random: std::mt19937_64's seed
  std::vector<SweepAxis> axes;
  std::optional<glm::ivec2> resolution;  // output.resolution: replaces the timeline's
  std::optional<int> samples;            // output.samples: replaces render.samples
};

// Parses and checks a sweep file; `folder` is what a relative `timeline:` is relative to.
// The first problem in document order is thrown as an InputError.
SweepFile parseSweepFile(std::string_view yamlText, const std::string& displayPath,
                         const std::filesystem::path& folder);

// Reads the file and parses it (relative timeline paths are relative to its folder). A file
// that cannot be read throws InputError(FileLoc{path}, "", "cannot read file: <reason>").
SweepFile loadSweepFile(const std::filesystem::path& path);

// "product", "zip", "random".
std::string_view sweepModeName(SweepMode mode);

}  // namespace fracaleido::timeline
