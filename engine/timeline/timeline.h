#pragma once
// engine/timeline: YAML text -> a typed Timeline in which every value keeps the file:line:column
// it was written at -> scene::FrameState at a time. The format (key names and
// semantics, a contract) is docs/timeline-format.md. yaml-cpp stays inside this module's .cpp files.
//
// Every user error is a core InputError whose what() reads "PATH:LINE:COL: error: KEY: message"
// (1-based; KEY is the dotted path such as "fractal.operators[2].plane_fold.normal").
//
// The defaults of the settings below are the look a timeline gets without saying otherwise:
// soft shadows, the sky light, specular highlights, AO that reads and 4 samples
// (docs/shading.md, "Defaults"); the seed's bare look is a snippet there. scene::FrameState's
// own defaults stay the seed's.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/errors.h"
#include "fractal/operator.h"
#include "scene/frame_state.h"
#include "timeline/audio_drive.h"
#include "timeline/overrides.h"
#include "timeline/track.h"

namespace fracaleido::timeline {

// One value of the timeline and where it came from.
//
// A number or vector may instead be a keyframe track (track.h); at() evaluates it. `value`
// then holds the value at the first key, which is what checks that look at the file rather
// than at a time see.
template <class T>
struct Param {
  Param() = default;
  explicit Param(T defaultValue) : value(std::move(defaultValue)) {}
  Param(T writtenValue, FileLoc where) : value(std::move(writtenValue)), loc(std::move(where)), defaulted(false) {}

  T value{};
  // Where the value is written. For a default: the map it would be written in (the file's
  // root map when the whole section is absent), so a message about it still points somewhere.
  FileLoc loc;
  bool defaulted = true;  // not written in the file: `value` is the documented default
  // The keyframes when the value is animated; nullptr: `value` at every time. Shared, so a
  // Timeline copies cheaply; a track never changes once read.
  std::shared_ptr<const Track> track;
  // `audio:` beside the value or track: adds a signal from the timeline's audio (audio_drive.h).
  std::shared_ptr<const AudioDrive> drive;

  bool animated() const { return track != nullptr || drive != nullptr; }

  // The value at timeSeconds. Throws InputError when a track's value, or the drive's sum,
  // breaks its rule there.
  T at(double timeSeconds) const {
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, int> || std::is_same_v<T, glm::vec3>) {
      if (!track && !drive) return value;
      glm::dvec3 v = track ? track->at(timeSeconds) : glm::dvec3(value);
      if (drive) v = drive->apply(v, timeSeconds);
      if constexpr (std::is_same_v<T, glm::vec3>)
        return glm::vec3(v);
      else
        return static_cast<T>(v.x);  // integers are rounded by the track and the drive
    }
    return value;
  }
};

// A value with an audio drive, for `bake-audio`: its path ("fractal.scale") and how to evaluate
// it without the Timeline's typed field.
struct DrivenValue {
  std::string path;
  std::shared_ptr<const Track> track;  // nullptr: `plain` at every time
  glm::dvec3 plain{0};
  std::shared_ptr<const AudioDrive> drive;

  glm::dvec3 at(double timeSeconds) const { return drive->apply(track ? track->at(timeSeconds) : plain, timeSeconds); }
};

// The most frames one timeline may have (about 9 hours at 30 fps): keeps frame numbers in an
// int and `validate`, which evaluates every frame, quick.
inline constexpr int kMaxFrames = 1'000'000;

struct OutputSettings {
  Param<glm::ivec2> resolution{{1280, 720}};  // pixels, each 1..16384; --resolution replaces it
  Param<double> fps{30};                      // 0 < fps <= 1000
  Param<double> durationSeconds{8};           // > 0; not used when `frames` is given
  std::optional<Param<int>> frames;           // >= 1; given instead of duration, never with it
};

struct RenderSettings {
  Param<int> maxSteps{200};  // 1..100000
  // nullopt is `auto`: |camera position| + 25, resolved at each time (the original's rule).
  std::optional<Param<float>> maxDistance;
  Param<float> detail{1.0f};  // > 0; higher = finer (the hit threshold is pixel_angle / detail)
  Param<int> samples{4};      // 1..64 per pixel
  // The shutter: the fraction of the frame interval, centred on the frame's time, that the
  // samples spread over (0..1; 0.5 a 180-degree shutter). 0: every sample sees the frame's time.
  Param<float> shutter{0.0f};
  // Over-relaxed sphere tracing's omega, 1..2. 1 is the seed's march (`t += dist`); above 1
  // the march steps omega*dist with Keinert et al.'s fallback: fewer steps, nearly the same
  // image (docs/shading.md, Performance).
  Param<float> overRelaxation{1.0f};
};

// One operator as authored: its descriptor and its parameters, in the descriptor's order.
// Numbers and angles are Param<float>, vectors and directions Param<glm::vec3> (directions
// normalised on load).
using OperatorParam = std::variant<Param<float>, Param<glm::vec3>>;

struct OperatorItem {
  const fractal::OperatorDescriptor* descriptor = nullptr;
  std::vector<OperatorParam> params;
  FileLoc loc;  // the item in fractal.operators
  // `iterations: [first, last]`: the estimator's iterations it applies in (not animatable: a
  // range where there was none is another shader); all by default.
  fractal::IterationRange iterations;
  FileLoc iterationsLoc;  // where it is written (the item's map when it is not)

  // The parameter of that key (InternalError if the operator has none, or it is the other type).
  const Param<float>& number(std::string_view key) const;
  const Param<glm::vec3>& vector(std::string_view key) const;
};

struct FractalSettings {
  Param<int> iterations{25};  // 1..1000
  Param<float> scale{2.0f};   // non-zero
  Param<glm::vec3> offset{{-1, -1, -1}};
  bool offsetIsPosition = false;        // `offset: position`: the point being estimated (Julia/Mandelbrot switch)
  std::vector<OperatorItem> operators;  // required, 1..FRAC_MAX_OPERATORS, applied in this order
};

struct CameraSettings {
  Param<glm::vec3> position;  // required
  Param<glm::vec3> lookAt{{0, 0, 0}};
  Param<glm::vec3> up{{0, 1, 0}};  // non-zero, not parallel to the view direction (checked per time)
  Param<float> fovDegrees{60.0f};  // vertical, 0 < fov < 180
  Param<float> rollDegrees{0.0f};  // about the view axis, counter-clockwise as seen by the camera
  Param<float> aperture{0.0f};     // the thin lens's radius, world units, >= 0; 0 a pinhole
  // Where the lens focuses: `focus_distance` (> 0, a depth along the view axis) or `focus:
  // {point}` (the depth of that point, which must lie ahead), at most one of them; neither is
  // `auto`, the distance from position to look_at.
  std::optional<Param<float>> focusDistance;
  std::optional<Param<glm::vec3>> focusPoint;
};

struct LightSettings {
  Param<glm::vec3> direction{{-0.57735027f, -0.57735027f, -0.57735027f}};  // unit; the way light travels
  Param<glm::vec3> color{{1, 1, 1}};                                       // sRGB-encoded 0..1, as authored
  Param<float> intensity{1.0f};                                            // >= 0
  std::optional<Param<glm::vec3>> position;  // a point light there (then `direction` is unused)
  Param<bool> shadows{true};                 // shadows: {enabled}
  Param<float> shadowSoftness{2.0f};         // shadows: {softness}: the light's angular diameter, degrees, 0..90
};

struct ShadingSettings {
  Param<float> ambient{0.4f};     // >= 0
  Param<float> diffuse{0.8f};     // >= 0
  Param<float> specular{0.3f};    // >= 0
  Param<float> shininess{32.0f};  // > 0 (Phong exponent)
};

struct ColoringSettings {
  Param<scene::ColoringMode> mode{scene::ColoringMode::OrbitTrap};
  // sRGB-encoded 0..1, as authored: the orbit-trap colours c1, c2, c3.
  std::array<Param<glm::vec3>, 3> colors{Param<glm::vec3>{{1, 0.3f, 0.1f}}, Param<glm::vec3>{{0.2f, 0.8f, 0.3f}},
                                         Param<glm::vec3>{{0.1f, 0.3f, 1}}};
  Param<glm::vec3> color{{0.8f, 0.8f, 0.8f}};  // sRGB: the solid colour (`mode: solid`)
  // The classic traps (origin_trap, plane_trap, point_trap) and their palette (docs/shading.md).
  Param<glm::vec3> point{{1, 1, 1}};        // point_trap's point
  Param<glm::vec3> planeNormal{{0, 0, 1}};  // plane_trap's plane: unit normal (normalised on load) ...
  Param<float> planeDistance{0.0f};         // ... and signed distance from the origin
  // Cosine palette colour(t) = a + b cos(2 pi (c t + d)); coefficients in sRGB-encoded space.
  Param<glm::vec3> paletteA{{0.55f, 0.5f, 0.45f}};
  Param<glm::vec3> paletteB{{0.4f, 0.35f, 0.3f}};
  Param<glm::vec3> paletteC{{1, 1, 1}};
  Param<glm::vec3> paletteD{{0, 0.15f, 0.3f}};
  Param<float> paletteFrequency{1.0f};  // palette cycles per unit of trap distance
  Param<float> paletteOffset{0.0f};     // shifts the palette along the trap distance
  // `gradient: [{at, color}, ...]`: 2..8 stops, `at` increasing in 0..1, colours sRGB as
  // authored; not animatable. Empty: none (the colours and the cosine palette as before).
  struct GradientStop {
    float at;
    glm::vec3 color;
  };
  std::vector<GradientStop> gradient;
};

// scene::AoState has no mode yet: the render module reads it from here.
enum class AoMode { Hbao, De };

struct AoSettings {
  Param<bool> enabled{true};
  Param<AoMode> mode{AoMode::Hbao};
  Param<float> radius{0.2f};             // > 0, world units
  Param<int> directions{8};              // 1..32
  Param<int> steps{6};                   // 1..32
  Param<float> strength{2.0f};           // >= 0
  Param<float> angleBiasDegrees{10.0f};  // HBAO: 0..60
  Param<int> blurRadius{4};              // HBAO: pixels each side, 0..16 (0: no blur)
  Param<float> blurSharpness{25.0f};     // HBAO: >= 0
};

// Distance fog: transmittance exp(-(density t)^2) along the ray (docs/shading.md).
struct FogSettings {
  Param<bool> enabled{false};
  Param<float> density{0.1f};  // per world unit, >= 0
};

// Sky light: the ambient term coloured by a hemisphere gradient along the normal, from
// `bottom` (facing down) to `top` (facing the camera's up), times intensity (docs/shading.md).
struct SkySettings {
  Param<bool> enabled{true};
  Param<glm::vec3> top{{0.65f, 0.7f, 0.8f}};      // sRGB-encoded 0..1, as authored
  Param<glm::vec3> bottom{{0.2f, 0.18f, 0.16f}};  // sRGB-encoded 0..1, as authored
  Param<float> intensity{1.0f};                   // >= 0
};

// Glow along each primary ray from the smallest DE it passes (docs/shading.md, "Glow").
struct GlowSettings {
  Param<bool> enabled{false};
  Param<glm::vec3> color{{0.4f, 0.6f, 1.0f}};  // sRGB-encoded 0..1, as authored
  Param<float> strength{0.5f};                 // >= 0
  Param<float> falloff{20.0f};                 // > 0, per world unit
};

// Names for the color module (engine/color decides what they mean; nothing is checked here
// beyond "a non-empty string").
struct ColorManagementSettings {
  Param<std::string> config{"builtin"};
  Param<std::string> display{"sRGB"};
  Param<std::string> view{"Standard"};
  Param<std::string> look{""};  // an OCIO look applied before the view; "" = none
  Param<float> exposure{0.0f};  // stops
};

// `audio: {file, offset, sha256}`: the soundtrack that drives values (`audio:` beside a value,
// audio_drive.h) and that video output carries (docs/audio.md).
struct AudioSettings {
  Param<std::string> file;         // as written, relative to the timeline's folder
  std::filesystem::path path;      // resolved against the timeline's folder
  Param<double> offsetSeconds{0};  // the audio starts this long after the timeline's time 0 (may be negative)
  // `sha256:` (written by bake-audio): the file's hash when it was baked. A baked timeline
  // needs no audio file; when the file is there its hash must match.
  std::optional<Param<std::string>> sha256;
  bool available = false;  // the file is there (always, unless a baked timeline's file is missing)

  // The audio's own time at timeline time t: t - offset.
  double audioTime(double timelineSeconds) const { return timelineSeconds - offsetSeconds.value; }
};

// A problem worth knowing that stops nothing: "PATH:LINE:COL: warning: KEY: message" (or
// "fracaleido: warning: FLAG: KEY: message" about a value from --set).
struct Warning {
  FileLoc loc;
  std::string key;
  std::string message;
  std::string text() const;
};

struct Timeline {
  std::string displayPath;  // as given to parseTimeline; starts every message
  std::string contentHash;  // fnv1a64 of the YAML text and the overrides as 16 hex digits, for output metadata
  int version = 1;

  OutputSettings output;
  RenderSettings render;
  FractalSettings fractal;
  CameraSettings camera;
  // `light:` is `lights: [it]`; without either, one default light. 1..8 lights.
  std::vector<LightSettings> lights{LightSettings{}};
  bool lightsWritten = false;  // the file says `lights:` (eval prints the list then, else `light`)
  ShadingSettings shading;
  ColoringSettings coloring;
  AoSettings ao;
  Param<glm::vec3> background{{0, 0, 0}};            // sRGB-encoded 0..1, as authored; the top colour of a gradient
  std::optional<Param<glm::vec3>> backgroundBottom;  // `background: {top, bottom}`: a vertical gradient
  FogSettings fog;
  ColorManagementSettings colorManagement;
  SkySettings sky;
  GlowSettings glow;
  std::optional<AudioSettings> audio;
  // What the file says that has no effect: keys the colouring mode ignores, keyframes after the
  // last frame. `still`, `render` and `validate` print them; they stop nothing.
  std::vector<Warning> warnings;
  // Every keyframe, in document order: the track's path ("camera.position") and the key's time
  // (`fracaleido preview` marks them on its time bar).
  struct KeyMark {
    std::string track;
    double timeSeconds = 0;
  };
  std::vector<KeyMark> keys;
  // Every value with an audio drive, in document order.
  std::vector<DrivenValue> driven;
};

// Parses and checks everything that does not depend on time; the first problem in document
// order is thrown as an InputError (a YAML syntax error first of all, then `version`).
// overrides (--set, overrides.h) are applied to the document first, in order, and read like
// the file's own values; a problem in one is located at its flag.
Timeline parseTimeline(std::string_view yamlText, const std::string& displayPath,
                       std::span<const Override> overrides = {});

// Reads the file and parses it with path.string() as the display path. A file that cannot be
// read throws InputError(FileLoc{path}, "", "cannot read file: <reason>").
Timeline loadTimelineFile(const std::filesystem::path& path, std::span<const Override> overrides = {});

// output.frames, or round(duration * fps): `duration: 2s` at 24 fps is 48 frames (0..47).
int frameCount(const Timeline& timeline);

// The time frame `frame` shows: frame / fps (not clamped).
double frameTime(const Timeline& timeline, int frame);

// Whether time t lies after the last frame's interval (it would show frame frameCount or
// later): what `still --time` and `eval --time` refuse, as `--frame` refuses such a frame.
bool isPastTheLastFrame(const Timeline& timeline, double timeSeconds);

// Which operators, in order: fixed for a timeline (changing it recompiles the shader).
fractal::OperatorStack operatorStack(const Timeline& timeline);

// Every field of the FrameState at timeSeconds: frame = floor(t * fps + 1e-9) clamped to the
// timeline's frames; max_distance resolved; colours decoded sRGB -> linear; directions
// normalised. Throws InputError for problems of the evaluated values: camera position equal
// to look_at (at camera.position), up parallel to the view direction (at camera.up).
scene::FrameState evaluate(const Timeline& timeline, double timeSeconds);

// When the sample at u (0..1) of the shutter interval of a frame at t happens, for a shutter of
// `shutter` (render.shutter at t): t + shutter (u - 1/2) / fps.
double shutterTime(const Timeline& timeline, double timeSeconds, float shutter, double u);

// evaluate() at t and, where render.shutter > 0 there, at the time of each sample of a frame at
// t (the centres of render.samples equal strata of the shutter interval: the times motion blur
// renders). Returns the state at t; throws what evaluate() throws at any of those times.
scene::FrameState evaluateWithSamples(const Timeline& timeline, double timeSeconds);

// evaluateWithSamples() at every frame time, so `fracaleido validate` reports problems that only
// appear at some times (or at some samples' times). Throws the first InputError.
void validateTimeline(const Timeline& timeline);

// "2.5s" or "2.5" -> 2.5 seconds. nullopt for anything else: negative, not finite, a space
// before the unit ("1.5 s"), another unit, garbage. Used by --time and by YAML time values.
std::optional<double> parseTimeSeconds(std::string_view text);

// `fracaleido eval`: the values at timeSeconds as JSON that mirrors the timeline (the same
// section and key names, every default resolved: max_distance as a number, the frame count),
// plain numbers in the units a timeline is written in (degrees, sRGB-encoded colours, unit
// directions, seconds), with "time" and "frame" first. Throws what evaluate() throws.
std::string evaluatedJson(const Timeline& timeline, double timeSeconds);

// Path safety: the CPU distance estimator at the camera, at every frame and between frames
// where the camera could have crossed a wall, against the width of a pixel's cone at the
// look_at distance. One warning per stretch of frames where the camera
// comes closer to the fractal than 4 pixels' cone width ("enters the fractal" below one),
// naming the closest time and the camera.position key nearest to it. Throws what evaluate()
// throws (validate the timeline first).
std::vector<Warning> cameraPathWarnings(const Timeline& timeline);

// The stretches behind those warnings, for drawing them (`fracaleido preview`'s path views).
struct PathStretch {
  int firstFrame = 0, lastFrame = 0;
  double firstTime = 0, lastTime = 0, closestTime = 0;
  bool inside = false;  // closer than one pixel's cone width: the camera enters the fractal
  Warning warning;
};
std::vector<PathStretch> cameraPathStretches(const Timeline& timeline);

}  // namespace fracaleido::timeline
