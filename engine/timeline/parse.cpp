// YAML text -> Timeline: one reader per section of the timeline (docs/timeline-format.md), each
// walking its map in document order so the first error in the file is the one reported.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>
#include <glm/geometric.hpp>

#include "core/hash.h"
#include "core/suggest.h"
#include "shaders/shared/frame_abi.h"
#include "timeline/audio_reader.h"
#include "timeline/enum_names.h"
#include "timeline/override_tree.h"
#include "timeline/text.h"
#include "timeline/timeline.h"
#include "timeline/track_reader.h"
#include "timeline/yaml_reader.h"

namespace fracaleido::timeline {

using namespace detail;

namespace {

constexpr int kMaxResolution = 16384;
constexpr size_t kMaxOperators = FRAC_MAX_OPERATORS;

// The keys each map may hold, in the order the documentation lists them.
constexpr std::string_view kTopKeys[] = {"version", "output",   "render", "fractal",    "camera",           "light",
                                         "shading", "coloring", "ao",     "background", "color_management", "fog",
                                         "sky",     "lights",   "glow",   "audio"};
constexpr std::string_view kOutputKeys[] = {"resolution", "fps", "duration", "frames"};
constexpr std::string_view kRenderKeys[] = {"max_steps", "max_distance",    "detail",
                                            "samples",   "over_relaxation", "shutter"};
constexpr std::string_view kFractalKeys[] = {"iterations", "scale", "offset", "operators"};
constexpr std::string_view kCameraKeys[] = {"position", "look_at",        "up",   "fov", "roll", "path",
                                            "aperture", "focus_distance", "focus"};
constexpr std::string_view kFocusKeys[] = {"point"};
constexpr std::string_view kLightKeys[] = {"direction", "color", "intensity", "shadows"};
constexpr std::string_view kListedLightKeys[] = {"direction", "position", "color", "intensity", "shadows"};
constexpr std::string_view kShadowKeys[] = {"enabled", "softness"};
constexpr std::string_view kShadingKeys[] = {"ambient", "diffuse", "specular", "shininess"};
constexpr std::string_view kColoringKeys[] = {
    "mode", "colors", "color", "point", "plane", "palette", "palette_frequency", "palette_offset", "gradient"};
constexpr std::string_view kGradientStopKeys[] = {"at", "color"};
constexpr std::string_view kTrapPlaneKeys[] = {"normal", "distance"};
constexpr std::string_view kPaletteKeys[] = {"a", "b", "c", "d"};
constexpr std::string_view kAoKeys[] = {"enabled",  "mode",       "radius",      "directions",    "steps",
                                        "strength", "angle_bias", "blur_radius", "blur_sharpness"};
constexpr std::string_view kFogKeys[] = {"enabled", "density"};
constexpr std::string_view kSkyKeys[] = {"enabled", "top", "bottom", "intensity"};
constexpr std::string_view kGlowKeys[] = {"enabled", "color", "strength", "falloff"};
constexpr std::string_view kGradientKeys[] = {"top", "bottom"};
constexpr std::string_view kColorManagementKeys[] = {"config", "display", "view", "look", "exposure"};

// The words of the enumerations, in the order messages list them, and what they mean.
constexpr std::string_view kColoringModes[] = {"orbit_trap", "solid", "origin_trap", "plane_trap", "point_trap"};
constexpr scene::ColoringMode kColoringModeValues[] = {scene::ColoringMode::OrbitTrap, scene::ColoringMode::Solid,
                                                       scene::ColoringMode::OriginTrap, scene::ColoringMode::PlaneTrap,
                                                       scene::ColoringMode::PointTrap};
constexpr std::string_view kAoModes[] = {"hbao", "de"};
constexpr AoMode kAoModeValues[] = {AoMode::Hbao, AoMode::De};
static_assert(std::size(kColoringModes) == std::size(kColoringModeValues), "a word for every colouring mode");
static_assert(std::size(kAoModes) == std::size(kAoModeValues), "a word for every AO mode");

}  // namespace

std::string_view detail::coloringModeName(scene::ColoringMode mode) {
  for (size_t i = 0; i < std::size(kColoringModeValues); ++i)
    if (kColoringModeValues[i] == mode) return kColoringModes[i];
  return "unknown";
}

std::string_view detail::aoModeName(AoMode mode) {
  for (size_t i = 0; i < std::size(kAoModeValues); ++i)
    if (kAoModeValues[i] == mode) return kAoModes[i];
  return "unknown";
}

// A value written in the file.
template <class T>
static Param<T> given(T value, const Field& field) {
  return Param<T>(std::move(value), field.loc);
}

// Points every default of a section at the section's map, so a message about a default value
// (say camera.up parallel to the view) still names a line; given values overwrite this.
template <class... P>
static void locateDefaults(const FileLoc& loc, P&... params) {
  ((params.loc = loc), ...);
}

// ---------------------------------------------------------------------------------------------
// YAML document

// yaml-cpp reports a tab in indentation as "illegal map value" or "end of map not found";
// a user cannot see the tab, so say it.
static std::string tabHint(std::string_view text, int zeroBasedLine) {
  size_t begin = 0;
  for (int line = 0; line < zeroBasedLine && begin != std::string_view::npos; ++line) {
    begin = text.find('\n', begin);
    if (begin != std::string_view::npos) ++begin;
  }
  if (begin == std::string_view::npos) return "";
  for (size_t i = begin; i < text.size() && (text[i] == ' ' || text[i] == '\t'); ++i)
    if (text[i] == '\t') return " (this line is indented with a tab; YAML needs spaces)";
  return "";
}

// The shape of one line for indentation hints: where its key starts and whether it opens a
// block ("key:" with nothing after it) or is a list item ("- key: ...").
struct LineShape {
  bool hasKey = false;
  bool item = false;
  bool opensBlock = false;
  int indent = 0;     // 0-based column of the first non-space character
  int keyColumn = 0;  // 0-based column of the key (after "- " for an item)
  std::string key;
};

static LineShape shapeOf(std::string_view line) {
  LineShape shape;
  size_t i = line.find_first_not_of(' ');
  if (i == std::string_view::npos || line[i] == '#') return shape;
  shape.indent = static_cast<int>(i);
  if (line.substr(i, 2) == "- ") {
    shape.item = true;
    i = line.find_first_not_of(' ', i + 2);
    if (i == std::string_view::npos) return shape;
  }
  size_t end = i;
  while (end < line.size() && (std::isalnum(static_cast<unsigned char>(line[end])) || line[end] == '_')) ++end;
  if (end == i || end >= line.size() || line[end] != ':') return shape;
  const std::string_view rest = line.substr(end + 1);
  const size_t next = rest.find_first_not_of(' ');
  if (!rest.empty() && rest[0] != ' ') return shape;  // "a:b" is a scalar, not a key
  shape.hasKey = true;
  shape.keyColumn = static_cast<int>(i);
  shape.key = std::string(line.substr(i, end - i));
  shape.opensBlock = next == std::string_view::npos || rest[next] == '#';
  return shape;
}

static std::vector<std::string_view> linesOf(std::string_view text) {
  std::vector<std::string_view> lines;
  for (size_t begin = 0; begin <= text.size();) {
    const size_t end = std::min(text.find('\n', begin), text.size());
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return lines;
}

// yaml-cpp says "end of map not found" or "end of sequence not found" at a key whose indentation
// fits no map above it; say which, and where the key belongs (docs/timeline-format.md). Columns
// in the hint are 1-based, as in the message's location.
static std::string indentationHint(std::string_view text, int zeroBasedLine) {
  const std::vector<std::string_view> lines = linesOf(text);
  if (zeroBasedLine < 1 || zeroBasedLine >= static_cast<int>(lines.size())) return "";
  const LineShape bad = shapeOf(lines[static_cast<size_t>(zeroBasedLine)]);
  if (!bad.hasKey) return "";
  int previous = zeroBasedLine - 1;
  while (previous >= 0 && !shapeOf(lines[static_cast<size_t>(previous)]).hasKey) --previous;
  if (previous < 0) return "";
  const LineShape above = shapeOf(lines[static_cast<size_t>(previous)]);
  const std::string key = "'" + bad.key + "'", aboveKey = "'" + above.key + "'";
  const std::string line = "line " + std::to_string(previous + 1);
  if (above.item && above.opensBlock && bad.keyColumn >= above.indent && bad.keyColumn <= above.keyColumn)
    return " (" + key + " is indented like the list item above it, " + line + ": indent it under " + aboveKey +
           ", deeper than column " + std::to_string(above.keyColumn + 1) + ")";
  if (!above.opensBlock && bad.keyColumn > above.keyColumn)
    return " (" + key + " is indented deeper than " + aboveKey + " above it, " + line +
           ", which has its value already: line it up with " + aboveKey + ", column " +
           std::to_string(above.keyColumn + 1) + ")";
  // The columns of the keys it could belong beside: the chain of maps above it.
  std::vector<std::string> beside;
  int column = 1 << 30;
  for (int l = zeroBasedLine - 1; l >= 0 && beside.size() < 3; --l) {
    const LineShape shape = shapeOf(lines[static_cast<size_t>(l)]);
    if (!shape.hasKey || shape.keyColumn >= column) continue;
    column = shape.keyColumn;
    beside.push_back("column " + std::to_string(column + 1) + " beside '" + shape.key + "'");
    if (shape.item) break;
  }
  if (beside.empty()) return "";
  std::string choices;
  for (size_t i = 0; i < beside.size(); ++i) choices += (i ? i + 1 == beside.size() ? " or " : ", " : "") + beside[i];
  return " (" + key + " lines up with no key above it: put it at " + choices + ")";
}

// yaml-cpp quotes the offending character as it is: a control byte or a stray byte of a
// binary file would reach the terminal raw. Shows such bytes as \xNN.
static std::string printable(const std::string& message) {
  std::string out;
  for (const char c : message) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 0xf];
    }
  }
  return out;
}

YAML::Node detail::loadDocument(std::string_view text, const std::string& displayPath) {
  const std::string owned(text);
  YAML::Node document;
  std::optional<YAML::Mark> second;
  try {
    document = YAML::Load(owned);
    second = secondDocumentStart(owned);
  } catch (const YAML::Exception& e) {
    FileLoc loc{displayPath};
    if (e.mark.line >= 0) loc = FileLoc{displayPath, e.mark.line + 1, e.mark.column + 1};
    // yaml-cpp 0.7 stops at 2000 nested sequences or maps with the message "bad file".
    if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&e))
      throw InputError(loc, "",
                       "sequences and maps nested more than " + std::to_string(deep->depth()) +
                           " levels deep (the YAML reader's limit)");
    std::string hint = e.mark.line >= 0 ? tabHint(text, e.mark.line) : "";
    if (hint.empty() && e.mark.line >= 0 && (e.msg == "end of map not found" || e.msg == "end of sequence not found"))
      hint = indentationHint(text, e.mark.line);
    throw InputError(loc, "", printable(e.msg) + hint);
  }
  if (second) {
    const FileLoc loc =
        second->line >= 0 ? FileLoc{displayPath, second->line + 1, second->column + 1} : FileLoc{displayPath};
    fail(loc, "", "expected one YAML document, found a second one (after '---')");
  }
  return document;
}

// ---------------------------------------------------------------------------------------------
// Sections

static void failBothLengths(const Field& second, std::string_view firstKey, const FileLoc& firstLoc) {
  fail(second, "give either duration or frames, not both (" + std::string(firstKey) + " is set " +
                   whereWritten(firstLoc) + ")");
}

static double readFps(const Field& field) {
  const double fps = readNumber(field);
  if (!(fps > 0 && fps <= 1000)) fail(field, "must be greater than 0 and at most 1000, got " + field.node.Scalar());
  return fps;
}

static OutputSettings readOutput(const Field& map) {
  OutputSettings output;
  locateDefaults(map.loc, output.resolution, output.fps, output.durationSeconds);
  std::optional<FileLoc> durationLoc, framesLoc;
  forEachEntry(map, kOutputKeys, [&](std::string_view key, const Field& value) {
    if (key == "resolution") {
      output.resolution = given(readResolution(value, kMaxResolution), value);
    } else if (key == "fps") {
      output.fps = given(readFps(value), value);
    } else if (key == "duration") {
      if (framesLoc) failBothLengths(value, "frames", *framesLoc);
      output.durationSeconds = given(readDurationSeconds(value), value);
      durationLoc = value.loc;
    } else if (key == "frames") {
      if (durationLoc) failBothLengths(value, "duration", *durationLoc);
      output.frames = given(readInteger(value, 1, kMaxFrames), value);
      framesLoc = value.loc;
    }
  });
  if (!output.frames) {
    // Known only once fps is read too (it may come after duration).
    const double seconds = output.durationSeconds.value, fps = output.fps.value;
    const double frames = std::round(seconds * fps);
    const std::string said = formatNumber(seconds) + "s at " + formatNumber(fps) + " fps is ";
    if (frames < 1) fail(output.durationSeconds.loc, "output.duration", said + "0 frames (at least 1 is needed)");
    if (frames > kMaxFrames)
      fail(output.durationSeconds.loc, "output.duration",
           said + formatNumber(frames) + " frames (at most " + std::to_string(kMaxFrames) + ")");
  }
  return output;
}

static RenderSettings readRender(const Field& map) {
  RenderSettings render;
  locateDefaults(map.loc, render.maxSteps, render.detail, render.samples, render.overRelaxation, render.shutter);
  forEachEntry(map, kRenderKeys, [&](std::string_view key, const Field& value) {
    if (key == "max_steps") {
      render.maxSteps = readIntegerParam(value, 1, 100000);
    } else if (key == "max_distance") {
      if (isWord(value, "auto")) {
        render.maxDistance.reset();
        return;
      }
      if (!isNumberScalar(value) && !value.node.IsMap())
        fail(value, "expected a number or 'auto', got " + describe(value.node) + suggestWord(value, "auto"));
      render.maxDistance = readNumberParam(value, ValueRule::greater(0));
    } else if (key == "detail") {
      render.detail = readNumberParam(value, ValueRule::greater(0));
    } else if (key == "samples") {
      render.samples = readIntegerParam(value, 1, 64);
    } else if (key == "over_relaxation") {
      render.overRelaxation = readNumberParam(value, ValueRule::between(1, 2));
    } else if (key == "shutter") {
      render.shutter = readNumberParam(value, ValueRule::between(0, 1));
    }
  });
  return render;
}

static ValueRule ruleOf(const fractal::NumberRange& range) {
  switch (range.kind) {
    case fractal::NumberRange::Kind::Any:
      return ValueRule::any();
    case fractal::NumberRange::Kind::Greater:
      return ValueRule::greater(range.low);
    case fractal::NumberRange::Kind::AtLeast:
      return ValueRule::atLeast(range.low);
    case fractal::NumberRange::Kind::Between:
      return ValueRule::between(range.low, range.high);
  }
  return ValueRule::any();
}

static OperatorParam readOperatorParam(const fractal::ParamSpec& spec, const Field& value) {
  switch (spec.kind) {
    case fractal::ParamKind::Number:
    case fractal::ParamKind::Angle:
      return readNumberParam(value, ruleOf(spec.range));
    case fractal::ParamKind::Vector:
      return readVectorParam(value);
    case fractal::ParamKind::Direction:
      return readDirectionParam(value);
  }
  throw InternalError("unknown parameter kind");
}

static OperatorParam defaultOperatorParam(const fractal::ParamSpec& spec, const FileLoc& mapLoc) {
  OperatorParam param;
  if (spec.kind == fractal::ParamKind::Number || spec.kind == fractal::ParamKind::Angle)
    param = Param<float>(spec.defaultValue.x);
  else
    param = Param<glm::vec3>(spec.defaultValue);
  std::visit([&](auto& p) { p.loc = mapLoc; }, param);
  return param;
}

// `low` <= `high` (a ParamSpec's atMost), reported at whichever of the two is written later
// (so, with both written, as soon as the second is read: still in document order).
static void checkAtMost(const OperatorItem& op, const fractal::ParamSpec& lowSpec, const std::string& path,
                        bool lowIsLater) {
  const Param<float>& low = op.number(lowSpec.key);
  const Param<float>& high = op.number(lowSpec.atMost);
  // With a track the two can cross at some times only: evaluate() checks every time.
  if (low.animated() || high.animated()) return;
  if (low.value <= high.value) return;
  // One of them set by --set: that one made the pair wrong, wherever it sits in the file.
  if (low.loc.fromFlag() != high.loc.fromFlag()) lowIsLater = low.loc.fromFlag();
  const auto described = [](const Param<float>& p) {
    return formatNumber(p.value) + (p.defaulted ? ", the default" : "");
  };
  if (lowIsLater)
    fail(low.loc, childPath(path, lowSpec.key),
         "must be at most " + std::string(lowSpec.atMost) + " (" + described(high) + "), got " +
             formatNumber(low.value));
  fail(high.loc, childPath(path, lowSpec.atMost),
       "must be at least " + std::string(lowSpec.key) + " (" + described(low) + "), got " + formatNumber(high.value));
}

static bool isDefaulted(const OperatorParam& param) {
  return std::visit([](const auto& p) { return p.defaulted; }, param);
}

static std::vector<std::string_view> paramKeys(const fractal::OperatorDescriptor& descriptor) {
  std::vector<std::string_view> keys;
  for (const fractal::ParamSpec& spec : descriptor.params) keys.push_back(spec.key);
  return keys;
}

// Beside an operator's parameters: the iterations it applies in.
constexpr std::string_view kIterationsKey = "iterations";
constexpr int kMaxIterations = 1000;  // fractal.iterations

// `iterations: [first, last]`, 0-based and inclusive.
static fractal::IterationRange readIterationRange(const Field& field) {
  if (field.node.IsMap())
    fail(field,
         "is not animatable (a range where there was none is another shader): expected 2 whole numbers "
         "[first, last], got a map");
  requireSequence(field, 2, "2 whole numbers [first, last]");
  const int first = readInteger(element(field, 0), 0, kMaxIterations - 1);
  const int last = readInteger(element(field, 1), 0, kMaxIterations - 1);
  if (first > last)
    fail(field, "the first iteration (" + std::to_string(first) + ") comes after the last (" + std::to_string(last) +
                    "): expected [first, last] with first <= last");
  return {first, last};
}

// An operator's parameters, in document order; the ones not written take the descriptor's
// defaults (located at the map), the required ones missing are an error.
static OperatorItem readOperatorBody(const fractal::OperatorDescriptor& descriptor, const Field& map,
                                     const FileLoc& itemLoc) {
  OperatorItem op{&descriptor, {}, itemLoc, {}, map.loc};
  for (const fractal::ParamSpec& spec : descriptor.params) op.params.push_back(defaultOperatorParam(spec, map.loc));
  const auto checkPairs = [&](std::string_view justRead, bool afterAll) {
    for (const fractal::ParamSpec& spec : descriptor.params) {
      if (spec.atMost.empty()) continue;
      const bool lowWritten = !isDefaulted(op.params[static_cast<size_t>(fractal::paramIndex(descriptor, spec.key))]);
      const bool highWritten =
          !isDefaulted(op.params[static_cast<size_t>(fractal::paramIndex(descriptor, spec.atMost))]);
      if (!afterAll && lowWritten && highWritten && (justRead == spec.key || justRead == spec.atMost))
        checkAtMost(op, spec, map.path, justRead == spec.key);
      // One of them written, the other a default: located at the written one.
      if (afterAll && lowWritten != highWritten) checkAtMost(op, spec, map.path, lowWritten);
    }
  };
  std::vector<std::string_view> keys = paramKeys(descriptor);
  keys.push_back(kIterationsKey);
  forEachEntry(map, keys, [&](std::string_view key, const Field& value) {
    if (key == kIterationsKey) {
      op.iterations = readIterationRange(value);
      op.iterationsLoc = value.loc;
      return;
    }
    const size_t index = static_cast<size_t>(fractal::paramIndex(descriptor, key));
    op.params[index] = readOperatorParam(descriptor.params[index], value);
    checkPairs(key, false);
  });
  for (size_t i = 0; i < descriptor.params.size(); ++i)
    if (descriptor.params[i].required && isDefaulted(op.params[i])) failMissingKey(map, descriptor.params[i].key);
  checkPairs("", true);
  return op;
}

static const std::string kOperatorForm = "a map with one operator name as its key (plane_fold: {...})";

// An item of fractal.operators: a map with exactly one key, the operator's name. The item's
// shape is checked before its parameters: a second key is most often a parameter that lost
// its indentation, and that is the message the user needs.
static OperatorItem readOperator(const Field& item) {
  const YAML::Node& node = item.node;
  if (node.IsScalar() && fractal::findOperator(node.Scalar()))
    fail(item, "expected a map with one operator name as its key (" + node.Scalar() + ": {...}), got '" +
                   node.Scalar() + "'");
  if (!node.IsMap()) fail(item, "expected " + kOperatorForm + ", got " + describe(node));
  if (node.size() == 0) fail(item, "expected " + kOperatorForm + ", got an empty map");

  auto entry = node.begin();
  const FileLoc nameLoc = locate(entry->first, item.loc, item.context);
  if (!entry->first.IsScalar()) fail(nameLoc, item.path, "expected an operator name, got " + describe(entry->first));
  const std::string name = entry->first.Scalar();
  const fractal::OperatorDescriptor* descriptor = fractal::findOperator(name);
  if (!descriptor) {
    const std::vector<std::string_view> names = fractal::operatorNames();
    std::string hint = didYouMean(name, names);
    if (hint.empty()) hint = " (expected " + quotedAlternatives(names) + ")";
    fail(nameLoc, item.path, "unknown operator '" + name + "'" + hint);
  }
  const Field body{entry->second, childPath(item.path, name), locate(entry->second, nameLoc, item.context),
                   item.context};

  if (++entry != node.end()) {
    const FileLoc secondLoc = locate(entry->first, item.loc, item.context);
    const std::string second = entry->first.IsScalar() ? entry->first.Scalar() : describe(entry->first);
    // A key --set added beside the file's operator (`operators[3].box_fold.limit` on a
    // sphere_fold): the path names another operator, or misses the operator's name.
    if (secondLoc.fromFlag() && secondLoc.flag != nameLoc.flag)
      fail(secondLoc, childPath(item.path, second),
           "not in this operator: " + item.path + " is " + name + " (set " + body.path + "." +
               joinAlternatives(paramKeys(*descriptor), " or ") + ")");
    if (second == name)
      fail(secondLoc, body.path, "duplicate key '" + name + "' (first defined " + whereWritten(nameLoc) + ")");
    if (fractal::paramIndex(*descriptor, second) >= 0)
      fail(secondLoc, childPath(item.path, second),
           "'" + second + "' is a parameter of " + name + ": indent it under '" + name + "'");
    fail(secondLoc, item.path,
         "expected one operator per item, got a second key '" + second + "' (start each operator with its own '- ')");
  }

  return readOperatorBody(*descriptor, body, item.loc);
}

static std::vector<OperatorItem> readOperators(const Field& field) {
  if (!field.node.IsSequence()) fail(field, "expected a sequence of operators, got " + describe(field.node));
  // The count first: it is a fact about the whole list, which starts before any item.
  const size_t count = field.node.size();
  if (count < 1 || count > kMaxOperators)
    fail(field, "expected 1 to " + std::to_string(kMaxOperators) + " operators, got " + std::to_string(count));
  std::vector<OperatorItem> operators;
  for (size_t i = 0; i < count; ++i) operators.push_back(readOperator(element(field, i)));
  return operators;
}

// A range that starts past the last iteration would never apply. With fractal.iterations
// animated, a range past the count at some times applies at the others: no error.
static void checkIterationRanges(const FractalSettings& fractal, const std::string& path) {
  if (fractal.iterations.animated()) return;
  const int count = fractal.iterations.value;
  for (size_t i = 0; i < fractal.operators.size(); ++i) {
    const OperatorItem& op = fractal.operators[i];
    if (op.iterations.all() || op.iterations.first < count) continue;
    fail(op.iterationsLoc,
         childPath(childPath(indexPath(childPath(path, "operators"), i), op.descriptor->name), kIterationsKey),
         "the range [" + std::to_string(op.iterations.first) + ", " + std::to_string(op.iterations.last) +
             "] starts past the last iteration (" + std::to_string(count - 1) + ": fractal.iterations is " +
             std::to_string(count) + "), so the operator would never apply");
  }
}

static FractalSettings readFractal(const Field& map) {
  FractalSettings fractal;
  locateDefaults(map.loc, fractal.iterations, fractal.scale, fractal.offset);
  bool hasOperators = false;
  forEachEntry(map, kFractalKeys, [&](std::string_view key, const Field& value) {
    if (key == "iterations") {
      fractal.iterations = readIntegerParam(value, 1, 1000);
    } else if (key == "scale") {
      fractal.scale = readNumberParam(value, ValueRule::nonZero());
    } else if (key == "offset") {
      fractal.offsetIsPosition = isWord(value, "position");
      if (fractal.offsetIsPosition) {
        fractal.offset.loc = value.loc;
        fractal.offset.defaulted = false;
      } else if (value.node.IsSequence() || value.node.IsMap()) {
        fractal.offset = readVectorParam(value);
      } else {
        fail(value, "expected 3 numbers [x, y, z] or 'position', got " + describe(value.node) +
                        suggestWord(value, "position"));
      }
    } else if (key == "operators") {
      fractal.operators = readOperators(value);
      hasOperators = true;
    }
  });
  if (!hasOperators) failMissingKey(map, "operators");
  checkIterationRanges(fractal, map.path);
  return fractal;
}

static constexpr std::string_view kOneFocus =
    "the lens focuses at focus_distance or at focus: {point}, not both: give one";

static CameraSettings readCamera(const Field& map) {
  CameraSettings camera;
  locateDefaults(map.loc, camera.lookAt, camera.up, camera.fovDegrees, camera.rollDegrees, camera.aperture);
  bool hasPosition = false, hasFocusDistance = false;
  CameraPath path;
  forEachEntry(map, kCameraKeys, [&](std::string_view key, const Field& value) {
    if (key == "position") {
      camera.position = readVectorParam(value, /*point=*/true);
      hasPosition = true;
    } else if (key == "look_at") {
      camera.lookAt = readVectorParam(value, /*point=*/true);
    } else if (key == "up") {
      // Kept as written; evaluate() normalises it once the view direction is known.
      camera.up = readNonZeroVectorParam(value);
    } else if (key == "fov") {
      camera.fovDegrees = readFovParam(value);
    } else if (key == "roll") {
      camera.rollDegrees = readNumberParam(value, ValueRule::any());
    } else if (key == "path") {
      path = readCameraPath(value);
    } else if (key == "aperture") {
      camera.aperture = readNumberParam(value, ValueRule::atLeast(0));
    } else if (key == "focus_distance") {
      if (camera.focusPoint) fail(value, std::string(kOneFocus));
      hasFocusDistance = true;  // `auto` too: it says where to focus as much as a number does
      if (isWord(value, "auto")) return;
      if (!isNumberScalar(value) && !value.node.IsMap())
        fail(value, "expected a number or 'auto', got " + describe(value.node) + suggestWord(value, "auto"));
      camera.focusDistance = readNumberParam(value, ValueRule::greater(0));
    } else if (key == "focus") {
      if (hasFocusDistance) fail(value, std::string(kOneFocus));
      if (!value.node.IsMap()) fail(value, "expected {point: [x, y, z]}, got " + describe(value.node));
      forEachEntry(value, kFocusKeys, [&](std::string_view, const Field& point) {
        camera.focusPoint = readVectorParam(point, /*point=*/true);
      });
      if (!camera.focusPoint) failMissingKey(value, "point");
    }
  });

  if (!hasPosition) failMissingKey(map, "position");
  applyCameraPath(camera.position, path);
  return camera;
}

// `light:` (directional, kLightKeys) or an item of `lights:` (kListedLightKeys: also `position`,
// a point light, instead of `direction`).
// A light's `shadows: {enabled, softness}`, or `shadows: true | false` for `{enabled: ...}`.
static void readShadows(const Field& field, LightSettings& light) {
  locateDefaults(field.loc, light.shadows, light.shadowSoftness);
  if (field.node.IsScalar()) {
    light.shadows = given(readBool(field), field);
    return;
  }
  forEachEntry(field, kShadowKeys, [&](std::string_view key, const Field& value) {
    if (key == "enabled")
      light.shadows = given(readBool(value), value);
    else
      light.shadowSoftness = readNumberParam(value, ValueRule::between(0, 90));
  });
}

static LightSettings readLight(const Field& map, std::span<const std::string_view> keys = kLightKeys) {
  LightSettings light;
  locateDefaults(map.loc, light.direction, light.color, light.intensity, light.shadows, light.shadowSoftness);
  forEachEntry(map, keys, [&](std::string_view key, const Field& value) {
    if (key == "direction") {
      if (light.position) fail(value, "a light has a direction (directional) or a position (a point light), not both");
      light.direction = readDirectionParam(value);
    } else if (key == "position") {
      if (!light.direction.defaulted)
        fail(value, "a light has a direction (directional) or a position (a point light), not both");
      light.position = readVectorParam(value, /*point=*/true);
    } else if (key == "color") {
      light.color = readColorParam(value);
    } else if (key == "intensity") {
      light.intensity = readNumberParam(value, ValueRule::atLeast(0));
    } else if (key == "shadows") {
      readShadows(value, light);
    }
  });
  return light;
}

static std::vector<LightSettings> readLights(const Field& field) {
  if (!field.node.IsSequence()) fail(field, "expected a sequence of lights, got " + describe(field.node));
  const size_t count = field.node.size();
  if (count < 1 || count > static_cast<size_t>(scene::kMaxLights))
    fail(field, "expected 1 to " + std::to_string(scene::kMaxLights) + " lights, got " + std::to_string(count));
  std::vector<LightSettings> lights;
  for (size_t i = 0; i < count; ++i) {
    const Field item = element(field, i);
    if (!item.node.IsMap()) fail(item, "expected a light {direction: [x, y, z], ...}, got " + describe(item.node));
    lights.push_back(readLight(item, kListedLightKeys));
  }
  return lights;
}

static ShadingSettings readShading(const Field& map) {
  ShadingSettings shading;
  locateDefaults(map.loc, shading.ambient, shading.diffuse, shading.specular, shading.shininess);
  forEachEntry(map, kShadingKeys, [&](std::string_view key, const Field& value) {
    if (key == "shininess") {
      shading.shininess = readNumberParam(value, ValueRule::greater(0));
      return;
    }
    Param<float>& target = key == "ambient" ? shading.ambient : key == "diffuse" ? shading.diffuse : shading.specular;
    target = readNumberParam(value, ValueRule::atLeast(0));
  });
  return shading;
}

// The named gradients (`gradient: fire`), sRGB stops; docs/shading.md shows each.
struct NamedGradient {
  std::string_view name;
  std::vector<ColoringSettings::GradientStop> stops;
};
static const std::vector<NamedGradient>& namedGradients() {
  static const std::vector<NamedGradient> gradients = {
      {"fire", {{0, {0.05f, 0, 0}}, {0.35f, {0.7f, 0.08f, 0}}, {0.65f, {1, 0.55f, 0.05f}}, {1, {1, 0.95f, 0.7f}}}},
      {"ice", {{0, {0.02f, 0.05f, 0.2f}}, {0.5f, {0.2f, 0.55f, 0.75f}}, {1, {0.9f, 0.97f, 1}}}},
      {"sunset",
       {{0, {0.2f, 0.05f, 0.35f}}, {0.4f, {0.8f, 0.2f, 0.45f}}, {0.7f, {1, 0.55f, 0.25f}}, {1, {1, 0.85f, 0.4f}}}},
      {"forest", {{0, {0.05f, 0.15f, 0.05f}}, {0.5f, {0.35f, 0.5f, 0.15f}}, {1, {0.85f, 0.8f, 0.55f}}}},
      {"metal", {{0, {0.1f, 0.11f, 0.13f}}, {0.6f, {0.55f, 0.57f, 0.6f}}, {1, {0.97f, 0.97f, 1}}}},
  };
  return gradients;
}

// coloring.gradient: a named gradient, or 2..kMaxGradientStops stops {at, color}, both required,
// `at` in 0..1 and increasing from stop to stop.
static std::vector<ColoringSettings::GradientStop> readGradient(const Field& field) {
  if (field.node.IsScalar()) {
    std::vector<std::string_view> names;
    for (const NamedGradient& gradient : namedGradients()) {
      if (gradient.name == field.node.Scalar()) return gradient.stops;
      names.push_back(gradient.name);
    }
    std::string hint = didYouMean(field.node.Scalar(), names);
    if (hint.empty()) hint = " (the named ones: " + quotedAlternatives(names) + ")";
    fail(field, "unknown gradient '" + field.node.Scalar() + "'" + hint);
  }
  if (!field.node.IsSequence())
    fail(field, "expected a gradient's name or a sequence of stops [{at: 0, color: [r, g, b]}, ...], got " +
                    describe(field.node));
  const size_t count = field.node.size();
  if (count < 2 || count > static_cast<size_t>(fractal::kMaxGradientStops))
    fail(field, "expected 2 to " + std::to_string(fractal::kMaxGradientStops) + " stops, got " + std::to_string(count));
  std::vector<ColoringSettings::GradientStop> stops;
  for (size_t i = 0; i < count; ++i) {
    const Field stop = element(field, i);
    if (!stop.node.IsMap()) fail(stop, "expected a stop {at: 0.5, color: [r, g, b]}, got " + describe(stop.node));
    std::optional<float> at;
    std::optional<glm::vec3> color;
    forEachEntry(stop, kGradientStopKeys, [&](std::string_view key, const Field& value) {
      if (key == "at") {
        const double position = readNumber(value);
        if (!(position >= 0 && position <= 1)) fail(value, "must be between 0 and 1, got " + formatNumber(position));
        if (!stops.empty() && !(position > stops.back().at))
          fail(value, "stops must come in increasing order: " + formatNumber(position) + " after " +
                          formatNumber(stops.back().at));
        at = static_cast<float>(position);
      } else {
        color = readColor(value);
      }
    });
    if (!at) failMissingKey(stop, "at");
    if (!color) failMissingKey(stop, "color");
    stops.push_back({*at, *color});
  }
  return stops;
}

// The keys of `coloring` that its mode (and a gradient) make no use of, each with what the
// mode takes instead: a warning each, at the key.
static void warnIgnoredColoringKeys(const ColoringSettings& coloring, const std::map<std::string, Field>& written,
                                    std::vector<Warning>& warnings) {
  using scene::ColoringMode;
  const ColoringMode mode = coloring.mode.value;
  const bool gradient = !coloring.gradient.empty();
  const std::string modeText = "mode: " + std::string(detail::coloringModeName(mode));
  std::vector<std::pair<std::string, std::string>> ignored;  // key, what is used instead
  const bool trap = mode != ColoringMode::Solid && mode != ColoringMode::OrbitTrap;
  const std::string colours = gradient                          ? "coloring.gradient"
                              : mode == ColoringMode::OrbitTrap ? "coloring.colors"
                              : mode == ColoringMode::Solid     ? "coloring.color"
                                                                : "the cosine palette";
  if (mode != ColoringMode::OrbitTrap || gradient) ignored.push_back({"colors", colours});
  if (mode != ColoringMode::Solid) ignored.push_back({"color", colours});
  if (mode != ColoringMode::PointTrap) ignored.push_back({"point", colours});
  if (mode != ColoringMode::PlaneTrap) ignored.push_back({"plane", colours});
  if (!trap || gradient) ignored.push_back({"palette", colours});
  if (!trap) {
    ignored.push_back({"palette_frequency", colours});
    ignored.push_back({"palette_offset", colours});
  }
  if (mode == ColoringMode::Solid) ignored.push_back({"gradient", colours});
  for (const auto& [key, instead] : ignored) {
    const auto it = written.find(key);
    if (it == written.end()) continue;
    const std::string why = key == "palette" && gradient && trap ? "coloring.gradient replaces the cosine palette"
                            : key == "colors" && gradient && mode == ColoringMode::OrbitTrap
                                ? "coloring.gradient replaces the colours' mix"
                                : modeText + " takes " + instead;
    warnings.push_back({it->second.loc, it->second.path, "has no effect: " + why});
  }
}

static ColoringSettings readColoring(const Field& map, std::vector<Warning>& warnings) {
  ColoringSettings coloring;
  std::map<std::string, Field> written;
  locateDefaults(map.loc, coloring.mode, coloring.colors[0], coloring.colors[1], coloring.colors[2], coloring.color,
                 coloring.point, coloring.planeNormal, coloring.planeDistance, coloring.paletteA, coloring.paletteB,
                 coloring.paletteC, coloring.paletteD, coloring.paletteFrequency, coloring.paletteOffset);
  forEachEntry(map, kColoringKeys, [&](std::string_view key, const Field& value) {
    written.emplace(std::string(key), value);
    if (key == "mode") {
      coloring.mode = given(kColoringModeValues[readChoice(value, kColoringModes)], value);
    } else if (key == "colors") {
      requireSequence(value, 3, "3 colours [[r, g, b], [r, g, b], [r, g, b]]");
      for (size_t i = 0; i < 3; ++i) {
        coloring.colors[i] = readColorParam(element(value, i));
      }
    } else if (key == "color") {
      coloring.color = readColorParam(value);
    } else if (key == "point") {
      coloring.point = readVectorParam(value);
    } else if (key == "plane") {
      forEachEntry(value, kTrapPlaneKeys, [&](std::string_view planeKey, const Field& part) {
        if (planeKey == "normal")
          coloring.planeNormal = readDirectionParam(part);
        else
          coloring.planeDistance = readNumberParam(part, ValueRule::any());
      });
    } else if (key == "palette") {
      forEachEntry(value, kPaletteKeys, [&](std::string_view coefficient, const Field& part) {
        Param<glm::vec3>& target = coefficient == "a"   ? coloring.paletteA
                                   : coefficient == "b" ? coloring.paletteB
                                   : coefficient == "c" ? coloring.paletteC
                                                        : coloring.paletteD;
        target = readVectorParam(part);
      });
    } else if (key == "palette_frequency") {
      coloring.paletteFrequency = readNumberParam(value, ValueRule::any());
    } else if (key == "palette_offset") {
      coloring.paletteOffset = readNumberParam(value, ValueRule::any());
    } else if (key == "gradient") {
      coloring.gradient = readGradient(value);
    }
  });
  warnIgnoredColoringKeys(coloring, written, warnings);
  return coloring;
}

static AoSettings readAo(const Field& map) {
  AoSettings ao;
  locateDefaults(map.loc, ao.enabled, ao.mode, ao.radius, ao.directions, ao.steps, ao.strength, ao.angleBiasDegrees,
                 ao.blurRadius, ao.blurSharpness);
  forEachEntry(map, kAoKeys, [&](std::string_view key, const Field& value) {
    if (key == "enabled") {
      ao.enabled = given(readBool(value), value);
    } else if (key == "mode") {
      ao.mode = given(kAoModeValues[readChoice(value, kAoModes)], value);
    } else if (key == "radius") {
      ao.radius = readNumberParam(value, ValueRule::atLeast(0));  // 0: no occlusion
    } else if (key == "directions") {
      ao.directions = readIntegerParam(value, 1, 32);
    } else if (key == "steps") {
      ao.steps = readIntegerParam(value, 1, 32);
    } else if (key == "strength") {
      ao.strength = readNumberParam(value, ValueRule::atLeast(0));
    } else if (key == "angle_bias") {
      ao.angleBiasDegrees = readNumberParam(value, ValueRule::between(0, 60));
    } else if (key == "blur_radius") {
      ao.blurRadius = readIntegerParam(value, 0, 16);
    } else if (key == "blur_sharpness") {
      ao.blurSharpness = readNumberParam(value, ValueRule::atLeast(0));
    }
  });
  return ao;
}

static SkySettings readSky(const Field& map) {
  SkySettings sky;
  locateDefaults(map.loc, sky.enabled, sky.top, sky.bottom, sky.intensity);
  forEachEntry(map, kSkyKeys, [&](std::string_view key, const Field& value) {
    if (key == "enabled")
      sky.enabled = given(readBool(value), value);
    else if (key == "top")
      sky.top = readColorParam(value);
    else if (key == "bottom")
      sky.bottom = readColorParam(value);
    else if (key == "intensity")
      sky.intensity = readNumberParam(value, ValueRule::atLeast(0));
  });
  return sky;
}

static GlowSettings readGlow(const Field& map) {
  GlowSettings glow;
  locateDefaults(map.loc, glow.enabled, glow.color, glow.strength, glow.falloff);
  forEachEntry(map, kGlowKeys, [&](std::string_view key, const Field& value) {
    if (key == "enabled")
      glow.enabled = given(readBool(value), value);
    else if (key == "color")
      glow.color = readColorParam(value);
    else if (key == "strength")
      glow.strength = readNumberParam(value, ValueRule::atLeast(0));
    else
      glow.falloff = readNumberParam(value, ValueRule::greater(0));
  });
  return glow;
}

static FogSettings readFog(const Field& map) {
  FogSettings fog;
  locateDefaults(map.loc, fog.enabled, fog.density);
  forEachEntry(map, kFogKeys, [&](std::string_view key, const Field& value) {
    if (key == "enabled")
      fog.enabled = given(readBool(value), value);
    else
      fog.density = readNumberParam(value, ValueRule::atLeast(0));
  });
  return fog;
}

// `background: [r, g, b]` (or a track of it), or `{top: [...], bottom: [...]}`, a vertical
// gradient; a map with `keys` is a track, not a gradient.
static void readBackground(const Field& value, Timeline& timeline) {
  const bool gradient = value.node.IsMap() && !value.node["keys"] && (value.node["top"] || value.node["bottom"]);
  if (!gradient) {
    timeline.background = readColorParam(value);
    return;
  }
  bool hasTop = false, hasBottom = false;
  forEachEntry(value, kGradientKeys, [&](std::string_view key, const Field& part) {
    if (key == "top") {
      timeline.background = readColorParam(part);
      hasTop = true;
    } else {
      timeline.backgroundBottom = readColorParam(part);
      hasBottom = true;
    }
  });
  if (!hasTop) failMissingKey(value, "top");
  if (!hasBottom) failMissingKey(value, "bottom");
}

static ColorManagementSettings readColorManagement(const Field& map) {
  ColorManagementSettings cm;
  locateDefaults(map.loc, cm.config, cm.display, cm.view, cm.look, cm.exposure);
  forEachEntry(map, kColorManagementKeys, [&](std::string_view key, const Field& value) {
    if (key == "exposure") {
      cm.exposure = readNumberParam(value, ValueRule::any());
      return;
    }
    Param<std::string>& target = key == "config"    ? cm.config
                                 : key == "display" ? cm.display
                                 : key == "look"    ? cm.look
                                                    : cm.view;
    target = given(readString(value), value);
  });
  return cm;
}

// ---------------------------------------------------------------------------------------------
// The whole file

// `version` is read before anything else wherever it is written: a file for another version
// may use keys this one does not know, and "unsupported version" is the useful message then.
static std::optional<int> readVersionFirst(const Field& top) {
  for (const auto& entry : top.node) {
    if (!entry.first.IsScalar() || entry.first.Scalar() != "version") continue;
    const FileLoc keyLoc = locate(entry.first, top.loc, top.context);
    const Field value{entry.second, "version", locate(entry.second, keyLoc, top.context), top.context};
    if (readIntegral(value) != 1)
      fail(value, "unsupported version " + value.node.Scalar() + " (this Fracaleido reads version 1)");
    return 1;
  }
  return std::nullopt;
}

static void readTimeline(const Field& top, Timeline& timeline) {
  if (top.node.IsNull()) fail(top, "expected a timeline (a map that starts with 'version: 1'), got an empty document");
  if (!top.node.IsMap())
    fail(top, "expected a timeline (a map that starts with 'version: 1'), got " + describe(top.node));
  const std::optional<int> version = readVersionFirst(top);

  // Every section is read exactly once: from its value if written, else from an empty node
  // (all defaults, located at the root map). `version` is already read; `section` skips it.
  bool seen[std::size(kTopKeys)] = {};
  constexpr size_t lightIndex = 5;
  static const std::string kOneLightOrList = "write one light (light) or a list of them (lights), not both";
  static_assert(kTopKeys[lightIndex] == "light");
  const auto section = [&](std::string_view key, const Field& value) {
    if (key == "output")
      timeline.output = readOutput(value);
    else if (key == "render")
      timeline.render = readRender(value);
    else if (key == "fractal")
      timeline.fractal = readFractal(value);
    else if (key == "camera")
      timeline.camera = readCamera(value);
    else if (key == "light") {
      // One of the two in a file; a --set of either replaces the file's (flags come last).
      if (timeline.lightsWritten && !value.loc.fromFlag()) fail(value, kOneLightOrList);
      timeline.lights = {readLight(value)};
      timeline.lightsWritten = false;
    } else if (key == "lights") {
      if (seen[lightIndex] && !value.loc.fromFlag()) fail(value, kOneLightOrList);
      timeline.lights = readLights(value);
      timeline.lightsWritten = true;
    } else if (key == "shading")
      timeline.shading = readShading(value);
    else if (key == "coloring")
      timeline.coloring = readColoring(value, timeline.warnings);
    else if (key == "ao")
      timeline.ao = readAo(value);
    else if (key == "color_management")
      timeline.colorManagement = readColorManagement(value);
    else if (key == "background")
      readBackground(value, timeline);
    else if (key == "fog")
      timeline.fog = readFog(value);
    else if (key == "sky")
      timeline.sky = readSky(value);
    else if (key == "glow")
      timeline.glow = readGlow(value);
    // `audio` is read first of all (parseTimeline): drives anywhere need it.
  };
  forEachEntry(top, kTopKeys, [&](std::string_view key, const Field& value) {
    for (size_t i = 0; i < std::size(kTopKeys); ++i)
      if (kTopKeys[i] == key) seen[i] = true;
    section(key, value);
  });
  if (!version) failMissingKey(top, "version");
  for (std::string_view required : {"fractal", "camera"})
    for (size_t i = 0; i < std::size(kTopKeys); ++i)
      if (kTopKeys[i] == required && !seen[i]) failMissingKey(top, required);

  timeline.version = *version;
  for (size_t i = 0; i < std::size(kTopKeys); ++i) {
    if (seen[i]) continue;
    if (kTopKeys[i] == "background")
      locateDefaults(top.loc, timeline.background);
    else if (kTopKeys[i] == "lights")
      continue;  // the default light is `light`'s
    else if (kTopKeys[i] == "light" && timeline.lightsWritten)
      continue;
    else
      section(kTopKeys[i], Field{YAML::Node(), std::string(kTopKeys[i]), top.loc, top.context});
  }
}

// The YAML text, then each override: a --set render is another render.
static std::string timelineHash(std::string_view yamlText, std::span<const Override> overrides) {
  uint64_t hash = fnv1a64(yamlText);
  for (const Override& override : overrides)
    hash = fnv1a64(std::string(1, '\0') + override.path + "=" + override.value, hash);
  return toHex(hash);
}

// A keyframe after the timeline's end is never shown; it only shapes the curve before it (a
// spline's tangent at the last frame), which is seldom what a key at frame 60 of 48 meant. Keys before 0
// are documented as the way to shape the start, and are not warned about.
static void warnKeysAfterTheEnd(const ReadContext& context, Timeline& timeline) {
  // The end is the last frame's interval's end (frames / fps): a key there, the usual last key
  // of a loop or a move, sets where the last frame's value comes from, and is no mistake.
  const int frames = frameCount(timeline);
  const double end = frames / timeline.output.fps.value;
  for (const ReadContext::KeyTime& key : context.keyTimes)
    if (key.timeSeconds > end + 1e-9)
      timeline.warnings.push_back({key.loc, key.path,
                                   "at " + detail::formatSeconds(key.timeSeconds) + ", after the timeline's end (" +
                                       detail::formatSeconds(end) + ", frames 0-" + std::to_string(frames - 1) +
                                       "): it is never shown, only shapes the curve before it"});
}

Timeline parseTimeline(std::string_view yamlText, const std::string& displayPath, std::span<const Override> overrides) {
  Timeline timeline;
  timeline.displayPath = displayPath;
  timeline.contentHash = timelineHash(yamlText, overrides);
  YAML::Node root = loadDocument(yamlText, displayPath);
  const FileLoc start{displayPath, 1, 1};
  ReadContext context;
  if (!overrides.empty()) root = applyOverrides(root, locate(root, start, nullptr), overrides, context);
  context.fps = peekReadContext(root).fps;  // after the overrides: --set output.fps changes it
  const FileLoc rootLoc = locate(root, start, &context);
  if (root.IsMap()) {
    readVersionFirst(Field{root, "", rootLoc, &context});  // an unsupported version says so first
    timeline.audio = readAudioFirst(root, rootLoc, displayPath, context);
  }
  readTimeline(Field{root, "", rootLoc, &context}, timeline);
  timeline.driven = std::move(context.driven);
  for (DrivenValue& driven : timeline.driven)  // camera.path re-timed the track after it was read
    if (driven.path == "camera.position") driven.track = timeline.camera.position.track;
  for (const ReadContext::KeyTime& key : context.keyTimes)  // "camera.position.keys[3]" -> camera.position
    timeline.keys.push_back({key.path.substr(0, key.path.rfind(".keys[")), key.timeSeconds});
  warnKeysAfterTheEnd(context, timeline);
  return timeline;
}

Timeline loadTimelineFile(const std::filesystem::path& path, std::span<const Override> overrides) {
  return parseTimeline(readTextFile(path), path.string(), overrides);
}

}  // namespace fracaleido::timeline
