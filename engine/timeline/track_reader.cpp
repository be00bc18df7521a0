#include "timeline/track_reader.h"

#include <cmath>
#include <functional>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/suggest.h"
#include "timeline/audio_reader.h"
#include "timeline/spherical.h"
#include "timeline/text.h"

namespace fracaleido::timeline::detail {
namespace {

// `audio` (a drive, audio_reader.h) may stand beside a track's keys or beside a plain `value`.
constexpr std::string_view kTrackKeys[] = {"keys", "interpolation", "ease", "extrapolate", "space", "audio"};
constexpr std::string_view kValueKeys[] = {"value", "audio"};
constexpr std::string_view kKeyKeys[] = {"time", "frame", "value", "interpolation", "ease", "handles"};
constexpr std::string_view kHandleKeys[] = {"in", "out"};
constexpr std::string_view kPathKeys[] = {"speed", "ease"};
constexpr std::string_view kSpeeds[] = {"keys", "constant"};

// Consecutive directions further apart than this have no well-defined arc between them.
constexpr double kOppositeDegrees = 179.9;

constexpr std::string_view kNoBezierOnDirections =
    "bezier is not available for directions (they turn on the unit sphere): use linear, smooth, catmull_rom or "
    "monotone";

// How the values of one kind are read and checked, plain or as keys.
struct ValueReading {
  TrackValue value = TrackValue::Number;
  ValueRule rule;
  int components = 1;
  std::function<glm::dvec3(const Field&)> readPlain;  // checked; as a track stores it
};

void checkRule(const Field& field, const ValueRule& rule, double value) {
  const std::string problem = rule.problem(value);
  if (!problem.empty()) fail(field, problem + ", got " + field.node.Scalar());
}

std::string seconds(double t) { return formatNumber(t) + " s"; }

// A key as written, before the track-wide defaults (which may come after `keys`) are known.
struct WrittenKey {
  TrackKey key;
  std::optional<Interpolation> interpolation;
  std::optional<Ease> ease;
  std::optional<Field> interpolationField, inField, outField;
  Field timeField;  // time or frame
  Field valueField;
};

// The track-wide settings as written.
struct WrittenTrack {
  std::optional<Interpolation> interpolation;
  std::optional<Field> interpolationField;
  std::optional<Ease> ease;
  Extrapolation extrapolate = Extrapolation::Hold;
  std::optional<Field> extrapolateField;
  ValueSpace space = ValueSpace::Linear;
  std::optional<Field> spaceField;
  std::vector<WrittenKey> keys;
};

Ease readEase(const Field& field) {
  if (!field.node.IsScalar()) fail(field, "expected an ease such as in_out_cubic, got " + describe(field.node));
  const std::string& name = field.node.Scalar();
  if (const std::optional<Ease> ease = easeFromName(name)) return *ease;
  std::string hint = didYouMean(name, easeNames());
  if (hint.empty())
    hint = " (expected none, or in_, out_ or in_out_ followed by " +
           joinAlternatives(std::span(kEaseCurveNames).subspan(1)) + ")";
  fail(field, "unknown ease '" + name + "'" + hint);
}

Interpolation readInterpolation(const Field& field) {
  return static_cast<Interpolation>(readChoice(field, kInterpolationNames));
}

// [dt, dv] for numbers, [dt, [dx, dy, dz]] for vectors; `out` points forward in time.
VectorHandle readHandle(const Field& field, int components, bool out) {
  requireSequence(field, 2, components == 1 ? "[dt, dv]" : "[dt, [dx, dy, dz]]");
  const Field dtField = element(field, 0), dvField = element(field, 1);
  const double dt = readNumber(dtField);
  if (out ? dt < 0 : dt > 0)
    fail(dtField, std::string(out ? "an out handle points forward in time: must be at least 0, got "
                                  : "an in handle points back in time: must be at most 0, got ") +
                      dtField.node.Scalar());
  const glm::dvec3 dv = components == 1 ? glm::dvec3(readNumber(dvField), 0, 0) : glm::dvec3(readVec3(dvField));
  return {dt, dv};
}

// time: 2.5s | 2.5 (seconds, may be negative) or frame: N (frame / fps).
double readKeyTime(const Field& field, bool isFrame) {
  if (isFrame) return readInteger(field, 0, kMaxFrames) / (field.context ? field.context->fps : ReadContext{}.fps);
  const std::optional<double> t = field.node.IsScalar() ? parseSignedSeconds(field.node.Scalar()) : std::nullopt;
  if (!t) fail(field, "expected a time in seconds (2.5s or 2.5), got " + describe(field.node));
  return *t;
}

WrittenKey readKey(const Field& item, const ValueReading& reading) {
  if (!item.node.IsMap()) fail(item, "expected a key {time: 2s, value: ...}, got " + describe(item.node));
  WrittenKey k{TrackKey{}, std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt, item, item};
  k.key.loc = item.loc;
  std::optional<Field> timeField, valueField;
  forEachEntry(item, kKeyKeys, [&](std::string_view key, const Field& value) {
    if (key == "time" || key == "frame") {
      if (timeField)
        fail(value, "give either time or frame, not both (" + timeField->path.substr(timeField->path.rfind('.') + 1) +
                        " is set " + whereWritten(timeField->loc) + ")");
      k.key.timeSeconds = readKeyTime(value, key == "frame");
      timeField = value;
    } else if (key == "value") {
      k.key.value = reading.readPlain(value);
      valueField = value;
    } else if (key == "interpolation") {
      k.interpolation = readInterpolation(value);
      k.interpolationField = value;
    } else if (key == "ease") {
      k.ease = readEase(value);
    } else if (key == "handles") {
      forEachEntry(value, kHandleKeys, [&](std::string_view side, const Field& handle) {
        const bool out = side == "out";
        (out ? k.key.out : k.key.in) = readHandle(handle, reading.components, out);
        (out ? k.outField : k.inField) = handle;
      });
    }
  });
  if (!timeField) fail(item, "missing required key 'time' (or 'frame')");
  if (!valueField) failMissingKey(item, "value");
  k.timeField = *timeField;
  k.valueField = *valueField;
  return k;
}

// Fails unless `key` comes after `previous` (index previousIndex) in time.
void checkOrder(const WrittenKey& key, const WrittenKey& previous, size_t previousIndex) {
  const double t = key.key.timeSeconds, before = previous.key.timeSeconds;
  if (t > before) return;
  const std::string previousName = "keys[" + std::to_string(previousIndex) + "]";
  if (t == before)
    fail(key.timeField, previousName + " is already at " + seconds(before) + " (each key needs its own time)");
  fail(key.timeField,
       "must be later than " + previousName + " at " + seconds(before) + " (keys go in time order), got " + seconds(t));
}

void checkNotOpposite(const WrittenKey& key, const WrittenKey& previous, size_t previousIndex) {
  const double degrees = angleBetween(key.key.value, previous.key.value) * 180 / std::numbers::pi;
  if (degrees <= kOppositeDegrees) return;
  fail(key.valueField, "points the opposite way to keys[" + std::to_string(previousIndex) + "] (" +
                           formatNumber(static_cast<float>(degrees)) +
                           " degrees apart): the turn between them has no direction; add a key in between");
}

std::vector<WrittenKey> readKeys(const Field& field, const ValueReading& reading) {
  if (!field.node.IsSequence()) fail(field, "expected a sequence of keys, got " + describe(field.node));
  if (field.node.size() == 0) fail(field, "expected at least one key, got an empty sequence");
  std::vector<WrittenKey> keys;
  for (size_t i = 0; i < field.node.size(); ++i) {
    const Field item = element(field, i);
    WrittenKey key = readKey(item, reading);
    if (item.context) item.context->keyTimes.push_back({item.loc, item.path, key.key.timeSeconds});
    if (i > 0) {
      checkOrder(key, keys.back(), i - 1);
      if (reading.value == TrackValue::Direction) checkNotOpposite(key, keys.back(), i - 1);
    }
    keys.push_back(std::move(key));
  }
  return keys;
}

WrittenTrack readWrittenTrack(const Field& map, const ValueReading& reading) {
  WrittenTrack track;
  bool hasKeys = false;
  forEachEntry(map, kTrackKeys, [&](std::string_view key, const Field& value) {
    if (key == "keys") {
      track.keys = readKeys(value, reading);
      hasKeys = true;
    } else if (key == "interpolation") {
      track.interpolation = readInterpolation(value);
      track.interpolationField = value;
    } else if (key == "ease") {
      track.ease = readEase(value);
    } else if (key == "extrapolate") {
      track.extrapolate = static_cast<Extrapolation>(readChoice(value, kExtrapolationNames));
      track.extrapolateField = value;
    } else if (key == "space") {
      track.space = static_cast<ValueSpace>(readChoice(value, kValueSpaceNames));
      track.spaceField = value;
    }  // `audio` is the caller's (readParamOf)
  });
  if (!hasKeys) failMissingKey(map, "keys");
  return track;
}

// space: log needs every key above 0, and makes no sense for directions, paths and fov.
void checkSpace(const WrittenTrack& track, const ValueReading& reading) {
  if (track.space != ValueSpace::Log) return;
  if (reading.value == TrackValue::Direction || reading.value == TrackValue::Point ||
      reading.value == TrackValue::FovDegrees) {
    const char* why = reading.value == TrackValue::Direction ? "directions turn on the sphere"
                      : reading.value == TrackValue::Point   ? "camera positions follow a path in space"
                                                             : "fov is always interpolated in log(tan(fov/2))";
    fail(*track.spaceField, std::string("log applies to numbers and vectors only (") + why + ")");
  }
  for (const WrittenKey& k : track.keys) {
    for (int c = 0; c < reading.components; ++c) {
      const Field at = reading.components == 1 ? k.valueField : element(k.valueField, static_cast<size_t>(c));
      if (!(k.key.value[c] > 0)) fail(at, "must be greater than 0 with space: log, got " + at.node.Scalar());
    }
  }
}

// A handle's end point must itself be a value the track's space can take.
void checkHandleEnd(const Field& field, const glm::dvec3& value, const VectorHandle& handle,
                    const ValueReading& reading, ValueSpace space) {
  for (int c = 0; c < reading.components; ++c) {
    const double end = value[c] + handle.dv[c];
    if (space == ValueSpace::Log && !(end > 0))
      fail(field, "the handle ends at " + formatNumber(end) +
                      ", which space: log cannot reach (values must be greater than 0)");
    if (reading.value == TrackValue::FovDegrees && !(end > 0 && end < 180))
      fail(field, "the handle ends at fov " + formatNumber(end) + ", outside 0 to 180 (exclusive)");
  }
}

// Handles shape a bezier segment: `out` the one a key starts, `in` the one it ends.
void checkHandles(const WrittenTrack& written, const std::vector<TrackKey>& keys, const ValueReading& reading) {
  for (size_t i = 0; i < keys.size(); ++i) {
    const WrittenKey& k = written.keys[i];
    const std::string name = "keys[" + std::to_string(i) + "]";
    if (k.outField) {
      if (i + 1 == keys.size()) fail(*k.outField, "the last key starts no segment, so its out handle has no use");
      if (keys[i].interpolation != Interpolation::Bezier)
        fail(*k.outField, "only bezier segments use handles, and " + name + " starts a " +
                              std::string(kInterpolationNames[static_cast<size_t>(keys[i].interpolation)]) +
                              " segment");
      checkHandleEnd(*k.outField, k.key.value, *k.key.out, reading, written.space);
    }
    if (k.inField) {
      if (i == 0) fail(*k.inField, "the first key ends no segment, so its in handle has no use");
      if (keys[i - 1].interpolation != Interpolation::Bezier)
        fail(*k.inField, "only bezier segments use handles, and the segment into " + name + " is " +
                             std::string(kInterpolationNames[static_cast<size_t>(keys[i - 1].interpolation)]));
      checkHandleEnd(*k.inField, k.key.value, *k.key.in, reading, written.space);
    }
  }
}

std::shared_ptr<const Track> buildTrack(const Field& map, const WrittenTrack& written, const ValueReading& reading) {
  checkSpace(written, reading);
  if (written.extrapolate == Extrapolation::Loop && written.keys.size() < 2)
    fail(*written.extrapolateField, "loop needs at least 2 keys (a period runs from the first key to the last)");
  const Interpolation fallback = reading.value == TrackValue::Point ? Interpolation::CatmullRom : Interpolation::Linear;
  const Interpolation trackDefault = written.interpolation.value_or(fallback);
  const bool direction = reading.value == TrackValue::Direction;
  if (direction && written.interpolation == Interpolation::Bezier)
    fail(*written.interpolationField, std::string(kNoBezierOnDirections));

  std::vector<TrackKey> keys;
  for (size_t i = 0; i < written.keys.size(); ++i) {
    const WrittenKey& k = written.keys[i];
    TrackKey key = k.key;
    key.interpolation = k.interpolation.value_or(trackDefault);
    key.ease = k.ease.value_or(written.ease.value_or(Ease{}));
    if (direction && key.interpolation == Interpolation::Bezier)
      fail(*k.interpolationField, std::string(kNoBezierOnDirections));
    keys.push_back(key);
  }
  checkHandles(written, keys, reading);
  TrackSettings settings;
  settings.value = reading.value;
  settings.extrapolate = written.extrapolate;
  settings.space = written.space;
  settings.path = map.path;
  settings.rule = reading.rule;
  return std::make_shared<const Track>(std::move(keys), std::move(settings));
}

std::optional<Field> entryOf(const Field& map, std::string_view key) {
  for (const auto& entry : map.node)
    if (entry.first.IsScalar() && entry.first.Scalar() == key) {
      const FileLoc keyLoc = locate(entry.first, map.loc, map.context);
      return Field{entry.second, childPath(map.path, key), locate(entry.second, keyLoc, map.context), map.context};
    }
  return std::nullopt;
}

// A plain value, a track, or either with an audio drive (`{value: 2, audio: {...}}`,
// `{keys: [...], audio: {...}}`), as a Param of T.
template <class T>
Param<T> readParamOf(const Field& field, const ValueReading& reading, T (*convert)(const glm::dvec3&)) {
  if (!field.node.IsMap()) return Param<T>(convert(reading.readPlain(field)), field.loc);
  const std::optional<Field> valueField = entryOf(field, "value"), keysField = entryOf(field, "keys");
  if (valueField && keysField)
    fail(*valueField, "give either value (a constant) or keys (a track), not both (keys are written " +
                          whereWritten(keysField->loc) + ")");
  const std::optional<Field> audioField = entryOf(field, "audio");
  if (audioField && !valueField && !keysField)
    fail(field, "missing required key 'value' (what the audio drive adds to) or 'keys' (a track)");
  Param<T> param;
  if (valueField) {
    forEachEntry(field, kValueKeys, [](std::string_view, const Field&) {});  // unknown and repeated keys
    param = Param<T>(convert(reading.readPlain(*valueField)), valueField->loc);
  } else {
    std::shared_ptr<const Track> track = buildTrack(field, readWrittenTrack(field, reading), reading);
    param = Param<T>(convert(track->at(track->keys().front().timeSeconds)), field.loc);
    param.track = std::move(track);
  }
  if (audioField) {
    param.drive = readAudioDrive(*audioField, reading.value, reading.rule, reading.components, field.path);
    // The base as Param::at sees it: the value already rounded to its type, so a baked key is
    // the very number the driven value is.
    if (field.context) field.context->driven.push_back({field.path, param.track, glm::dvec3(param.value), param.drive});
  }
  return param;
}

float toFloat(const glm::dvec3& v) { return static_cast<float>(v.x); }
int toInt(const glm::dvec3& v) { return static_cast<int>(std::lround(v.x)); }
glm::vec3 toVec3(const glm::dvec3& v) { return glm::vec3(v); }

}  // namespace

Param<float> readNumberParam(const Field& field, ValueRule rule) {
  const ValueReading reading{TrackValue::Number, rule, 1, [rule](const Field& f) {
                               const double v = readNumber(f);
                               checkRule(f, rule, v);
                               return glm::dvec3(v, 0, 0);
                             }};
  return readParamOf<float>(field, reading, toFloat);
}

Param<float> readFovParam(const Field& field) {
  const ValueRule rule = ValueRule::betweenExclusive(0, 180);
  const ValueReading reading{TrackValue::FovDegrees, rule, 1, [rule](const Field& f) {
                               const double v = readNumber(f);
                               checkRule(f, rule, v);
                               return glm::dvec3(v, 0, 0);
                             }};
  return readParamOf<float>(field, reading, toFloat);
}

Param<int> readIntegerParam(const Field& field, int min, int max) {
  const ValueReading reading{TrackValue::Integer, ValueRule::between(min, max), 1,
                             [min, max](const Field& f) { return glm::dvec3(readInteger(f, min, max), 0, 0); }};
  return readParamOf<int>(field, reading, toInt);
}

Param<glm::vec3> readVectorParam(const Field& field, bool point) {
  const ValueReading reading{point ? TrackValue::Point : TrackValue::Vector, ValueRule::any(), 3,
                             [](const Field& f) { return glm::dvec3(readVec3(f)); }};
  return readParamOf<glm::vec3>(field, reading, toVec3);
}

Param<glm::vec3> readNonZeroVectorParam(const Field& field) {
  const ValueReading reading{TrackValue::Vector, ValueRule::nonZeroVector(), 3,
                             [](const Field& f) { return glm::dvec3(readNonZeroVec3(f)); }};
  return readParamOf<glm::vec3>(field, reading, toVec3);
}

Param<glm::vec3> readDirectionParam(const Field& field) {
  // Normalised in double, so tiny but non-zero vectors (1e-30) do not underflow to NaN.
  const ValueReading reading{TrackValue::Direction, ValueRule::any(), 3,
                             [](const Field& f) { return glm::normalize(glm::dvec3(readNonZeroVec3(f))); }};
  return readParamOf<glm::vec3>(field, reading, toVec3);
}

Param<glm::vec3> readColorParam(const Field& field) {
  const ValueReading reading{TrackValue::Vector, ValueRule::between(0, 1), 3,
                             [](const Field& f) { return glm::dvec3(readColor(f)); }};
  return readParamOf<glm::vec3>(field, reading, toVec3);
}

CameraPath readCameraPath(const Field& field) {
  CameraPath path;
  path.loc = field.loc;
  bool constant = false;
  std::optional<Ease> ease;
  std::optional<Field> easeField;
  forEachEntry(field, kPathKeys, [&](std::string_view key, const Field& value) {
    if (key == "speed") {
      constant = readChoice(value, kSpeeds) == 1;
    } else {
      ease = readEase(value);
      easeField = value;
    }
  });
  if (easeField && !constant) fail(*easeField, "an ease along the path needs speed: constant");
  if (constant) path.constantSpeed = PathTiming{ease.value_or(Ease{})};
  return path;
}

void applyCameraPath(Param<glm::vec3>& position, const CameraPath& path) {
  if (!path.constantSpeed) return;
  if (!position.track || position.track->keys().size() < 2)
    fail(path.loc, "camera.path", "speed: constant needs camera.position to be a keyframe track with at least 2 keys");
  TrackSettings settings = position.track->settings();
  settings.timing = *path.constantSpeed;
  position.track = std::make_shared<const Track>(position.track->keys(), std::move(settings));
}

ReadContext peekReadContext(const YAML::Node& root) {
  ReadContext context;
  if (!root.IsMap()) return context;
  for (const auto& section : root) {
    if (!section.first.IsScalar() || section.first.Scalar() != "output" || !section.second.IsMap()) continue;
    for (const auto& entry : section.second) {
      if (!entry.first.IsScalar() || entry.first.Scalar() != "fps" || !entry.second.IsScalar()) continue;
      const std::optional<double> fps = parseNumber(entry.second.Scalar());
      if (fps && *fps > 0 && *fps <= 1000) context.fps = *fps;
    }
  }
  return context;
}

}  // namespace fracaleido::timeline::detail
