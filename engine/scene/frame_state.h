#pragma once
// FrameState: the plain numbers one frame needs. It is the only thing that crosses from
// animation (engine/timeline) into rendering (engine/render): no YAML, no tracks, no locations.
// Colours here are scene-linear (decoded from the timeline's sRGB on load); angles in degrees.
// What each field does to the picture: docs/shading.md. The defaults here are the seed's bare
// look (one light without shadows, no sky, no specular, one sample), which tests build frames
// from; a timeline's defaults are richer (timeline/timeline.h).
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "fractal/distance_estimator.h"
#include "fractal/orbit_traps.h"
#include "fractal/palette.h"

namespace fracaleido::scene {

struct CameraState {
  glm::vec3 position{0, 0, 4};
  glm::vec3 lookAt{0, 0, 0};
  glm::vec3 up{0, 1, 0};
  float fovDegrees = 60;    // vertical field of view, 0 < fov < 180
  float rollDegrees = 0;    // about the view axis, counter-clockwise as seen by the camera
  float aperture = 0;       // thin lens radius, world units; 0 is a pinhole
  float focusDistance = 4;  // resolved: the depth along the view axis that the lens keeps sharp (> 0)
};

struct MarchState {
  int maxSteps = 200;
  float maxDistance = 0;  // resolved: `auto` is |camera position| + 25
  float detail = 1.0f;    // higher = finer
  int samples = 1;        // anti-aliasing: 1..64 stratified sub-pixel samples per pixel
  // render.over_relaxation: the step multiplier of over-relaxed sphere tracing (fractal::march).
  // 1 = the seed's plain steps (the march of docs/shading.md, the default); fractal::kOverRelaxation is
  // the measured best: the same image within a pixel cone, fewer DE evaluations (docs/shading.md).
  float overRelaxation = 1.0f;
  // render.shutter: the fraction of the frame interval the samples spread over (0: none).
  float shutter = 0;
};

// A directional light (travelling along `direction`) or, with `point`, a point light at
// `position` whose intensity falls off as 1/d^2.
struct LightState {
  glm::vec3 direction{-0.57735f, -0.57735f, -0.57735f};  // unit; the direction light travels
  glm::vec3 color{1, 1, 1};                              // linear
  float intensity = 1;
  bool point = false;
  glm::vec3 position{0, 0, 0};
  // Soft shadows towards it (fractal::softShadow); softness is the light's angular diameter.
  bool shadows = false;
  float shadowSoftnessDegrees = 2;  // 0 = hard, < 180
};
inline constexpr int kMaxLights = 8;  // FRAC_MAX_LIGHTS

struct ShadingState {
  float ambient = 0.2f;
  float diffuse = 0.8f;
  float specular = 0.0f;
  float shininess = 4.0f;
};

// Solid and OrbitTrap are the seed's; the three classic traps take the minimum over the
// distance estimator's orbit of a distance (fractal/orbit_traps.h) and colour it through the
// palette.
enum class ColoringMode { Solid, OrbitTrap, OriginTrap, PlaneTrap, PointTrap };

struct ColoringState {
  ColoringMode mode = ColoringMode::OrbitTrap;
  glm::vec3 colors[3] = {{1, 0.3f, 0.1f}, {0.2f, 0.8f, 0.3f}, {0.1f, 0.3f, 1}};  // linear
  glm::vec3 solid{0.8f, 0.8f, 0.8f};                                             // linear
  fractal::TrapShapes traps;       // the point and the plane of PointTrap and PlaneTrap
  fractal::CosinePalette palette;  // trap distance -> colour; its coefficients are sRGB-encoded
  float paletteFrequency = 1.0f;   // palette cycles per unit of trap distance
  float paletteOffset = 0.0f;      // shifts the palette along the trap distance (animatable cycling)
  // coloring.gradient (none: empty): replaces the orbit trap's colours and the cosine palette.
  std::vector<fractal::GradientStop> gradient;
};

// Horizon-based AO over the G-buffer (Bavoil, Sainz & Dimitrov 2008) or the distance
// estimator sampled along the normal (view-independent; the reference HBAO is tuned against).
enum class AoMode { Hbao, De };

// Defaults tuned against AoMode::De on the shipped presets (docs/shading.md, "How close HBAO gets").
struct AoState {
  bool enabled = true;
  float radius = 0.1f;  // world units, >= 0 (0: no occlusion)
  int directions = 8;   // HBAO: screen-space directions, 1..32
  int steps = 6;        // HBAO: samples per direction, 1..32
  float strength = 1;   // occlusion multiplier, >= 0: ao = clamp(1 - strength * occlusion, 0, 1)
  AoMode mode = AoMode::Hbao;
  float angleBiasDegrees = 10;  // HBAO: horizons below this elevation above the tangent plane do not occlude, 0..60
  int blurRadius = 4;           // HBAO: pixels each side of the separable cross-bilateral blur, 0..16 (0: off)
  float blurSharpness = 25;     // HBAO: how strongly depth and normal differences stop the blur, >= 0
};

// Optional distance fog: the fractal fades into the background with distance along the ray.
// Transmittance exp(-(density * t)^2) multiplies RGB and A alike, so the EXR stays a
// premultiplied image without background that fades into whatever it is composited over.
struct FogState {
  bool enabled = false;
  float density = 0.1f;  // per world unit along the ray, >= 0
};

// The sky light (SkySettings): the ambient term's colour for a normal n is
// mix(bottom, top, 0.5 + 0.5 dot(n, up)) * intensity; without it, the light's colour.
struct SkyState {
  bool enabled = false;
  glm::vec3 top{0.65f, 0.7f, 0.8f};      // linear
  glm::vec3 bottom{0.2f, 0.18f, 0.16f};  // linear
  float intensity = 1;
};

// Glow along each primary ray from the smallest DE d it sees: emission colour * strength *
// (exp(-falloff d) - exp(-5)) / (1 - exp(-5)) where falloff d < 5, misses included.
struct GlowState {
  bool enabled = false;
  glm::vec3 color{0.133f, 0.319f, 1.0f};  // linear (sRGB [0.4, 0.6, 1])
  float strength = 0.5f;                  // >= 0
  float falloff = 20;                     // per world unit, > 0
};
inline constexpr float kGlowReach = 5.0f;  // FRAC_GLOW_REACH: no glow where falloff * d >= this
// The DE beyond which a ray does not glow.
inline float glowReach(const GlowState& glow) { return kGlowReach / glow.falloff; }

struct FrameState {
  double timeSeconds = 0;
  int frame = 0;
  glm::ivec2 resolution{1280, 720};
  fractal::FractalParams fractal;
  CameraState camera;
  MarchState march;
  std::vector<LightState> lights{LightState{}};  // 1..kMaxLights
  ShadingState shading;
  ColoringState coloring;
  AoState ao;
  glm::vec3 background{0, 0, 0};  // linear: behind the fractal (the top row's colour when there is a gradient)
  // Linear: when set, the background is a vertical gradient from `background` at the top row
  // to this colour at the bottom row (in screen space, so it does not move with the camera).
  std::optional<glm::vec3> backgroundBottom;
  FogState fog;
  SkyState sky;
  GlowState glow;
  float exposure = 0;  // stops
};

}  // namespace fracaleido::scene
