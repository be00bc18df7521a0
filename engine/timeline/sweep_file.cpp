#include "timeline/sweep_file.h"

#include <yaml-cpp/yaml.h>

#include "timeline/text.h"
#include "timeline/timeline.h"
#include "timeline/yaml_reader.h"

namespace fracaleido::timeline {

using namespace detail;

namespace {

constexpr std::string_view kSweepKeys[] = {"timeline", "time", "frame_range", "mode",
                                           "count",    "seed", "axes",        "output"};
constexpr std::string_view kAxisKeys[] = {"param", "values", "range"};
constexpr std::string_view kRangeKeys[] = {"from", "to", "steps", "log"};
constexpr std::string_view kSweepOutputKeys[] = {"resolution", "samples"};
constexpr std::string_view kModeNames[] = {"product", "zip", "random"};  // SweepMode order

constexpr int kMaxResolution = 16384;  // as a timeline's output.resolution
constexpr int kMaxSamples = 64;        // as a timeline's render.samples
constexpr size_t kMaxAxes = 16;
constexpr size_t kMaxComponents = 4;
// Seeds stay exact in a YAML number (a double) and in manifest.json.
constexpr double kMaxSeed = 9007199254740992.0;  // 2^53

// A number, or a vector of up to 4 numbers.
SweepValue readSweepValue(const Field& field) {
  if (!field.node.IsSequence()) return {readNumber(field)};
  const size_t size = field.node.size();
  if (size == 0 || size > kMaxComponents)
    fail(field, "expected a number or a vector of 1 to 4 numbers, got a sequence of " + std::to_string(size));
  SweepValue value;
  for (size_t i = 0; i < size; ++i) value.push_back(readNumber(element(field, i)));
  return value;
}

std::string shapeOf(const SweepValue& value) {
  return value.size() == 1 ? "a number" : std::to_string(value.size()) + " numbers";
}

// Every value of an axis has the shape of its first: a swept path holds one kind of value.
void requireShape(const Field& field, const SweepValue& value, const SweepValue& first, const std::string& firstName) {
  if (value.size() != first.size())
    fail(field, "expected " + shapeOf(first) + " like " + firstName + ", got " +
                    (field.node.IsSequence() ? shapeOf(value) : describe(field.node)));
}

void requirePositive(const Field& field, const SweepValue& value) {
  for (const double v : value)
    if (!(v > 0)) fail(field, "log: true needs values greater than 0, got " + formatNumber(v));
}

struct RangeFields {
  std::optional<Field> steps;  // where `steps` was written, for the mode checks
};

SweepRange readRange(const Field& map, RangeFields& fields) {
  SweepRange range;
  std::optional<Field> from, to;
  forEachEntry(map, kRangeKeys, [&](std::string_view key, const Field& value) {
    if (key == "from") {
      range.from = readSweepValue(value);
      from = value;
    } else if (key == "to") {
      range.to = readSweepValue(value);
      to = value;
    } else if (key == "steps") {
      range.steps = readInteger(value, 1, kMaxSweepVariants);
      fields.steps = value;
    } else if (key == "log") {
      range.log = readBool(value);
    }
  });
  if (!map.node.IsMap()) fail(map, "expected a map {from, to, steps}, got " + describe(map.node));
  if (!from) failMissingKey(map, "from");
  if (!to) failMissingKey(map, "to");
  requireShape(*to, range.to, range.from, map.path + ".from");
  if (range.log) {
    requirePositive(*from, range.from);
    requirePositive(*to, range.to);
  }
  return range;
}

struct AxisFields {
  Field item;
  RangeFields range;
};

SweepAxis readAxis(const Field& item, AxisFields& fields) {
  SweepAxis axis;
  axis.loc = item.loc;
  axis.key = item.path;
  if (!item.node.IsMap())
    fail(item,
         "expected an axis {param: PATH, values: [...]} or {param: PATH, range: {...}}, got " + describe(item.node));
  bool hasParam = false;
  std::optional<FileLoc> valuesLoc, rangeLoc;
  forEachEntry(item, kAxisKeys, [&](std::string_view key, const Field& value) {
    if (key == "param") {
      axis.param = readString(value);
      hasParam = true;
    } else if (key == "values") {
      if (rangeLoc)
        fail(value, "give values or range, not both (range is set at line " + std::to_string(rangeLoc->line) + ")");
      valuesLoc = value.loc;
      if (!value.node.IsSequence() || value.node.size() == 0)
        fail(value, "expected a non-empty sequence of values, got " + describe(value.node));
      for (size_t i = 0; i < value.node.size(); ++i) {
        const Field entry = element(value, i);
        axis.values.push_back(readSweepValue(entry));
        requireShape(entry, axis.values.back(), axis.values.front(), value.path + "[0]");
      }
    } else if (key == "range") {
      if (valuesLoc)
        fail(value, "give values or range, not both (values is set at line " + std::to_string(valuesLoc->line) + ")");
      rangeLoc = value.loc;
      axis.range = readRange(value, fields.range);
    }
  });
  if (!hasParam) failMissingKey(item, "param");
  if (!valuesLoc && !rangeLoc) fail(item, "missing required key 'values' (or 'range')");
  return axis;
}

// `frame_range: 0-47` (or one frame, `12`).
SweepFrameRange readFrameRange(const Field& field) {
  SweepFrameRange range;
  range.loc = field.loc;
  if (isNumberScalar(field)) {
    range.first = range.last = readInteger(field, 0, kMaxFrames - 1);
    return range;
  }
  const std::string expected = "expected FIRST-LAST frames such as 0-47, got ";
  if (!field.node.IsScalar()) fail(field, expected + describe(field.node));
  const std::string& text = field.node.Scalar();
  const size_t dash = text.find('-');
  const auto frameOf = [&](std::string_view part) {
    const std::optional<double> n = parseNumber(part);
    if (part.empty() || part.front() == '+' || !n || *n != static_cast<double>(static_cast<long long>(*n)) || *n < 0 ||
        *n >= kMaxFrames)
      fail(field, expected + "'" + text + "'");
    return static_cast<int>(*n);
  };
  if (dash == std::string::npos || dash == 0) fail(field, expected + "'" + text + "'");
  range.first = frameOf(std::string_view(text).substr(0, dash));
  range.last = frameOf(std::string_view(text).substr(dash + 1));
  if (range.last < range.first)
    fail(field, "the last frame (" + std::to_string(range.last) + ") is before the first (" +
                    std::to_string(range.first) + ")");
  return range;
}

void readOutputOverrides(const Field& map, SweepFile& sweep) {
  forEachEntry(map, kSweepOutputKeys, [&](std::string_view key, const Field& value) {
    if (key == "resolution")
      sweep.resolution = readResolution(value, kMaxResolution);
    else if (key == "samples")
      sweep.samples = readInteger(value, 1, kMaxSamples);
  });
}

// The checks that need the whole file (mode may be written after the axes).
void checkModeRules(const SweepFile& sweep, const Field& root, const std::vector<AxisFields>& axisFields,
                    const std::optional<Field>& countField, const std::optional<Field>& seedField,
                    const Field& axesField) {
  if (sweep.mode == SweepMode::Random) {
    if (!countField) fail(root, "missing required key 'count' (mode: random draws count variants)");
    return;
  }
  const std::string modeName(sweepModeName(sweep.mode));
  if (countField)
    fail(*countField, "count is for mode: random; mode " + modeName + " makes its variants from the axes");
  if (seedField) fail(*seedField, "seed is for mode: random; mode " + modeName + " draws nothing");
  for (size_t i = 0; i < sweep.axes.size(); ++i)
    if (sweep.axes[i].range && sweep.axes[i].range->steps == 0)
      fail(axisFields[i].item.loc, axisFields[i].item.path + ".range",
           "missing required key 'steps' (mode " + modeName + " takes steps values from the range)");
  if (sweep.mode == SweepMode::Zip) {
    const size_t expected = sweep.axes.front().valueCount();
    for (size_t i = 1; i < sweep.axes.size(); ++i)
      if (sweep.axes[i].valueCount() != expected)
        fail(axisFields[i].item, "mode zip pairs the axes' values, so every axis needs as many as axes[0] (" +
                                     std::to_string(expected) + "); this one has " +
                                     std::to_string(sweep.axes[i].valueCount()));
    return;
  }
  // At most 16 axes of at most 100000 values: the product fits a double exactly enough to compare.
  double variants = 1;
  for (const SweepAxis& axis : sweep.axes) variants *= static_cast<double>(axis.valueCount());
  if (variants > kMaxSweepVariants)
    fail(axesField, "the product of the axes gives " +
                        (variants < 1e18 ? std::to_string(static_cast<long long>(variants)) : formatNumber(variants)) +
                        " variants (at most " + std::to_string(kMaxSweepVariants) + ")");
}

void readSweep(const Field& root, SweepFile& sweep, const std::filesystem::path& folder) {
  if (!root.node.IsMap()) fail(root, "expected a sweep (a map with timeline and axes), got " + describe(root.node));
  std::optional<Field> timelineField, timeField, framesField, countField, seedField, axesField;
  std::vector<AxisFields> axisFields;
  forEachEntry(root, kSweepKeys, [&](std::string_view key, const Field& value) {
    if (key == "timeline") {
      const std::filesystem::path path = readString(value);
      sweep.timeline = path.is_absolute() ? path : folder / path;
      sweep.timelineLoc = value.loc;
      timelineField = value;
    } else if (key == "time") {
      if (framesField)
        fail(value, "give either time or frame_range, not both (frame_range is set at line " +
                        std::to_string(framesField->loc.line) + ")");
      const std::optional<double> seconds =
          value.node.IsScalar() ? parseTimeSeconds(value.node.Scalar()) : std::nullopt;
      if (!seconds) fail(value, "expected seconds such as 2.5s or 2.5 (not negative), got " + describe(value.node));
      sweep.timeSeconds = *seconds;
      timeField = value;
    } else if (key == "frame_range") {
      if (timeField)
        fail(value, "give either time or frame_range, not both (time is set at line " +
                        std::to_string(timeField->loc.line) + ")");
      sweep.frames = readFrameRange(value);
      framesField = value;
    } else if (key == "mode") {
      sweep.mode = static_cast<SweepMode>(readChoice(value, kModeNames));
    } else if (key == "count") {
      sweep.count = readInteger(value, 1, kMaxSweepVariants);
      countField = value;
    } else if (key == "seed") {
      const double seed = readIntegral(value);
      if (seed < 0 || seed > kMaxSeed) fail(value, "must be between 0 and 2^53, got " + value.node.Scalar());
      sweep.seed = static_cast<std::uint64_t>(seed);
      seedField = value;
    } else if (key == "axes") {
      axesField = value;
      if (!value.node.IsSequence() || value.node.size() == 0)
        fail(value, "expected a non-empty sequence of axes, got " + describe(value.node));
      if (value.node.size() > kMaxAxes)
        fail(value, "at most " + std::to_string(kMaxAxes) + " axes, got " + std::to_string(value.node.size()));
      for (size_t i = 0; i < value.node.size(); ++i) {
        AxisFields fields{element(value, i), {}};
        sweep.axes.push_back(readAxis(fields.item, fields));
        for (size_t j = 0; j < i; ++j)
          if (sweep.axes[j].param == sweep.axes[i].param)
            fail(fields.item,
                 "param '" + sweep.axes[i].param + "' is already swept by axes[" + std::to_string(j) + "]");
        axisFields.push_back(std::move(fields));
      }
    } else if (key == "output") {
      readOutputOverrides(value, sweep);
    }
  });
  if (!timelineField) failMissingKey(root, "timeline");
  if (!axesField) failMissingKey(root, "axes");
  checkModeRules(sweep, root, axisFields, countField, seedField, *axesField);
}

}  // namespace

std::string_view sweepModeName(SweepMode mode) { return kModeNames[static_cast<size_t>(mode)]; }

SweepFile parseSweepFile(std::string_view yamlText, const std::string& displayPath,
                         const std::filesystem::path& folder) {
  SweepFile sweep;
  sweep.displayPath = displayPath;
  const YAML::Node root = loadDocument(yamlText, displayPath);
  if (root.IsNull())
    fail(FileLoc{displayPath, 1, 1}, "", "expected a sweep (a map with timeline and axes), got an empty document");
  readSweep(Field{root, "", locate(root, FileLoc{displayPath, 1, 1}, nullptr), nullptr}, sweep, folder);
  return sweep;
}

SweepFile loadSweepFile(const std::filesystem::path& path) {
  return parseSweepFile(readTextFile(path), path.string(), path.parent_path());
}

}  // namespace fracaleido::timeline
