// YAML text -> Timeline: one reader per section of the timeline contract (design.md), each
// walking its map in document order so the first error in the file is the one reported.
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "core/hash.h"
#include "core/suggest.h"
#include "shaders/shared/frame_abi.h"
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
constexpr std::string_view kTopKeys[] = {"version", "output",   "render", "fractal",    "camera",          "light",
                                         "shading", "coloring", "ao",     "background", "color_management", "fog"};
constexpr std::string_view kOutputKeys[] = {"resolution", "fps", "duration", "frames"};
constexpr std::string_view kRenderKeys[] = {"max_steps", "max_distance", "detail", "samples", "over_relaxation"};
constexpr std::string_view kFractalKeys[] = {"iterations", "scale", "offset", "operators"};
constexpr std::string_view kCameraKeys[] = {"position", "look_at", "up", "fov", "roll", "path"};
constexpr std::string_view kLightKeys[] = {"direction", "color", "intensity"};
constexpr std::string_view kShadingKeys[] = {"ambient", "diffuse", "specular", "shininess"};
constexpr std::string_view kColoringKeys[] = {"mode",  "colors",  "color",             "point",
                                              "plane", "palette", "palette_frequency", "palette_offset"};
constexpr std::string_view kTrapPlaneKeys[] = {"normal", "distance"};
constexpr std::string_view kPaletteKeys[] = {"a", "b", "c", "d"};
constexpr std::string_view kAoKeys[] = {"enabled",    "mode",       "radius",      "directions",    "steps",
                                        "strength",   "angle_bias", "blur_radius", "blur_sharpness"};
constexpr std::string_view kFogKeys[] = {"enabled", "density"};
constexpr std::string_view kGradientKeys[] = {"top", "bottom"};
constexpr std::string_view kColorManagementKeys[] = {"config", "display", "view", "look", "exposure"};

constexpr std::string_view kPlaneFoldKeys[] = {"normal"};
constexpr std::string_view kRotationKeys[] = {"axis", "angle"};
constexpr std::string_view kBoxFoldKeys[] = {"limit"};
constexpr std::string_view kSphereFoldKeys[] = {"min_radius2", "fixed_radius2"};
// Indexed by fractal::OperatorKind.
constexpr std::span<const std::string_view> kOperatorKeys[] = {kPlaneFoldKeys, kRotationKeys, kBoxFoldKeys,
                                                              kSphereFoldKeys};

// The words of the enumerations, in the order messages list them, and what they mean.
constexpr std::string_view kColoringModes[] = {"orbit_trap", "solid", "origin_trap", "plane_trap", "point_trap"};
constexpr scene::ColoringMode kColoringModeValues[] = {scene::ColoringMode::OrbitTrap, scene::ColoringMode::Solid,
                                                       scene::ColoringMode::OriginTrap, scene::ColoringMode::PlaneTrap,
                                                       scene::ColoringMode::PointTrap};
constexpr std::string_view kAoModes[] = {"hbao", "de"};
constexpr AoMode kAoModeValues[] = {AoMode::Hbao, AoMode::De};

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

static bool contains(std::span<const std::string_view> names, std::string_view name) {
  for (std::string_view n : names)
    if (n == name) return true;
  return false;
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
      throw InputError(loc, "", "sequences and maps nested more than " + std::to_string(deep->depth()) +
                                    " levels deep (the YAML reader's limit)");
    throw InputError(loc, "", printable(e.msg) + (e.mark.line >= 0 ? tabHint(text, e.mark.line) : ""));
  }
  if (second) {
    const FileLoc loc = second->line >= 0 ? FileLoc{displayPath, second->line + 1, second->column + 1} : FileLoc{displayPath};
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
  locateDefaults(map.loc, render.maxSteps, render.detail, render.samples, render.overRelaxation);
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
    }
  });
  return render;
}

static PlaneFoldParams readPlaneFold(const Field& map) {
  PlaneFoldParams fold;
  bool hasNormal = false;
  forEachEntry(map, kPlaneFoldKeys, [&](std::string_view, const Field& value) {
    fold.normal = readDirectionParam(value);
    hasNormal = true;
  });
  if (!hasNormal) failMissingKey(map, "normal");
  return fold;
}

static RotationParams readRotation(const Field& map) {
  RotationParams rotation;
  bool hasAxis = false, hasAngle = false;
  forEachEntry(map, kRotationKeys, [&](std::string_view key, const Field& value) {
    if (key == "axis") {
      rotation.axis = readDirectionParam(value);
      hasAxis = true;
    } else {
      rotation.angleDegrees = readNumberParam(value, ValueRule::any());
      hasAngle = true;
    }
  });
  if (!hasAxis) failMissingKey(map, "axis");
  if (!hasAngle) failMissingKey(map, "angle");
  return rotation;
}

static BoxFoldParams readBoxFold(const Field& map) {
  BoxFoldParams fold;
  locateDefaults(map.loc, fold.limit);
  forEachEntry(map, kBoxFoldKeys, [&](std::string_view, const Field& value) {
    fold.limit = readNumberParam(value, ValueRule::greater(0));
  });
  return fold;
}

// 0 < min_radius2 <= fixed_radius2, reported at whichever of the two is written later (so,
// with both written, as soon as the second is read: still in document order).
static void checkSphereFoldRadii(const SphereFoldParams& fold, const std::string& path, bool minIsLater) {
  // With a track the two can cross at some times only: evaluate() checks every time.
  if (fold.minRadius2.animated() || fold.fixedRadius2.animated()) return;
  if (fold.minRadius2.value <= fold.fixedRadius2.value) return;
  // One of them set by --set: that one made the pair wrong, wherever it sits in the file.
  if (fold.minRadius2.loc.fromFlag() != fold.fixedRadius2.loc.fromFlag()) minIsLater = fold.minRadius2.loc.fromFlag();
  const auto described = [](const Param<float>& p) {
    return formatNumber(p.value) + (p.defaulted ? ", the default" : "");
  };
  if (minIsLater)
    fail(fold.minRadius2.loc, childPath(path, "min_radius2"),
         "must be at most fixed_radius2 (" + described(fold.fixedRadius2) + "), got " +
             formatNumber(fold.minRadius2.value));
  fail(fold.fixedRadius2.loc, childPath(path, "fixed_radius2"),
       "must be at least min_radius2 (" + described(fold.minRadius2) + "), got " +
           formatNumber(fold.fixedRadius2.value));
}

static SphereFoldParams readSphereFold(const Field& map) {
  SphereFoldParams fold;
  locateDefaults(map.loc, fold.minRadius2, fold.fixedRadius2);
  forEachEntry(map, kSphereFoldKeys, [&](std::string_view key, const Field& value) {
    const bool isMin = key == "min_radius2";
    (isMin ? fold.minRadius2 : fold.fixedRadius2) = readNumberParam(value, ValueRule::greater(0));
    if (!fold.minRadius2.defaulted && !fold.fixedRadius2.defaulted) checkSphereFoldRadii(fold, map.path, isMin);
  });
  // One of them written, the other a default: located at the written one.
  if (fold.minRadius2.defaulted != fold.fixedRadius2.defaulted)
    checkSphereFoldRadii(fold, map.path, !fold.minRadius2.defaulted);
  return fold;
}

static const std::string kOperatorForm = "a map with one operator name as its key (plane_fold: {...})";

// An item of fractal.operators: a map with exactly one key, the operator's name. The item's
// shape is checked before its parameters: a second key is most often a parameter that lost
// its indentation, and that is the message the user needs.
static OperatorItem readOperator(const Field& item) {
  const YAML::Node& node = item.node;
  if (node.IsScalar() && fractal::operatorFromName(node.Scalar()))
    fail(item, "expected a map with one operator name as its key (" + node.Scalar() + ": {...}), got '" +
                   node.Scalar() + "'");
  if (!node.IsMap()) fail(item, "expected " + kOperatorForm + ", got " + describe(node));
  if (node.size() == 0) fail(item, "expected " + kOperatorForm + ", got an empty map");

  auto entry = node.begin();
  const FileLoc nameLoc = locate(entry->first, item.loc, item.context);
  if (!entry->first.IsScalar()) fail(nameLoc, item.path, "expected an operator name, got " + describe(entry->first));
  const std::string name = entry->first.Scalar();
  const std::optional<fractal::OperatorKind> kind = fractal::operatorFromName(name);
  if (!kind) {
    std::string hint = didYouMean(name, fractal::kOperatorNames);
    if (hint.empty()) hint = " (expected " + quotedAlternatives(fractal::kOperatorNames) + ")";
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
               joinAlternatives(kOperatorKeys[static_cast<size_t>(*kind)], " or ") + ")");
    if (second == name)
      fail(secondLoc, body.path, "duplicate key '" + name + "' (first defined " + whereWritten(nameLoc) + ")");
    if (contains(kOperatorKeys[static_cast<size_t>(*kind)], second))
      fail(secondLoc, childPath(item.path, second),
           "'" + second + "' is a parameter of " + name + ": indent it under '" + name + "'");
    fail(secondLoc, item.path,
         "expected one operator per item, got a second key '" + second + "' (start each operator with its own '- ')");
  }

  OperatorItem op{PlaneFoldParams{}, item.loc};
  switch (*kind) {
    case fractal::OperatorKind::PlaneFold:
      op.params = readPlaneFold(body);
      break;
    case fractal::OperatorKind::Rotation:
      op.params = readRotation(body);
      break;
    case fractal::OperatorKind::BoxFold:
      op.params = readBoxFold(body);
      break;
    case fractal::OperatorKind::SphereFold:
      op.params = readSphereFold(body);
      break;
  }
  return op;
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
  return fractal;
}

static CameraSettings readCamera(const Field& map) {
  CameraSettings camera;
  locateDefaults(map.loc, camera.lookAt, camera.up, camera.fovDegrees, camera.rollDegrees);
  bool hasPosition = false;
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
    }
  });
  if (!hasPosition) failMissingKey(map, "position");
  applyCameraPath(camera.position, path);
  return camera;
}

static LightSettings readLight(const Field& map) {
  LightSettings light;
  locateDefaults(map.loc, light.direction, light.color, light.intensity);
  forEachEntry(map, kLightKeys, [&](std::string_view key, const Field& value) {
    if (key == "direction") {
      light.direction = readDirectionParam(value);
    } else if (key == "color") {
      light.color = readColorParam(value);
    } else if (key == "intensity") {
      light.intensity = readNumberParam(value, ValueRule::atLeast(0));
    }
  });
  return light;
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

static ColoringSettings readColoring(const Field& map) {
  ColoringSettings coloring;
  locateDefaults(map.loc, coloring.mode, coloring.colors[0], coloring.colors[1], coloring.colors[2], coloring.color,
                 coloring.point, coloring.planeNormal, coloring.planeDistance, coloring.paletteA, coloring.paletteB,
                 coloring.paletteC, coloring.paletteD, coloring.paletteFrequency, coloring.paletteOffset);
  forEachEntry(map, kColoringKeys, [&](std::string_view key, const Field& value) {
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
        if (planeKey == "normal") coloring.planeNormal = readDirectionParam(part);
        else coloring.planeDistance = readNumberParam(part, ValueRule::any());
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
    }
  });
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

static FogSettings readFog(const Field& map) {
  FogSettings fog;
  locateDefaults(map.loc, fog.enabled, fog.density);
  forEachEntry(map, kFogKeys, [&](std::string_view key, const Field& value) {
    if (key == "enabled") fog.enabled = given(readBool(value), value);
    else fog.density = readNumberParam(value, ValueRule::atLeast(0));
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
  if (top.node.IsNull())
    fail(top, "expected a timeline (a map that starts with 'version: 1'), got an empty document");
  if (!top.node.IsMap())
    fail(top, "expected a timeline (a map that starts with 'version: 1'), got " + describe(top.node));
  const std::optional<int> version = readVersionFirst(top);

  // Every section is read exactly once: from its value if written, else from an empty node
  // (all defaults, located at the root map). `version` is already read; `section` skips it.
  bool seen[std::size(kTopKeys)] = {};
  const auto section = [&](std::string_view key, const Field& value) {
    if (key == "output") timeline.output = readOutput(value);
    else if (key == "render") timeline.render = readRender(value);
    else if (key == "fractal") timeline.fractal = readFractal(value);
    else if (key == "camera") timeline.camera = readCamera(value);
    else if (key == "light") timeline.light = readLight(value);
    else if (key == "shading") timeline.shading = readShading(value);
    else if (key == "coloring") timeline.coloring = readColoring(value);
    else if (key == "ao") timeline.ao = readAo(value);
    else if (key == "color_management") timeline.colorManagement = readColorManagement(value);
    else if (key == "background") readBackground(value, timeline);
    else if (key == "fog") timeline.fog = readFog(value);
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
    if (kTopKeys[i] == "background") locateDefaults(top.loc, timeline.background);
    else section(kTopKeys[i], Field{YAML::Node(), std::string(kTopKeys[i]), top.loc, top.context});
  }
}

// The YAML text, then each override: a --set render is another render.
static std::string timelineHash(std::string_view yamlText, std::span<const Override> overrides) {
  uint64_t hash = fnv1a64(yamlText);
  for (const Override& override : overrides)
    hash = fnv1a64(std::string(1, '\0') + override.path + "=" + override.value, hash);
  return toHex(hash);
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
  readTimeline(Field{root, "", locate(root, start, &context), &context}, timeline);
  return timeline;
}

Timeline loadTimelineFile(const std::filesystem::path& path, std::span<const Override> overrides) {
  return parseTimeline(readTextFile(path), path.string(), overrides);
}

}  // namespace fracaleido::timeline
