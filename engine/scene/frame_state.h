#pragma once
// FrameState: the plain numbers one frame needs. It is the only thing that crosses from
// animation (engine/timeline) into rendering (engine/render): no YAML, no tracks, no locations.
// Colours here are scene-linear (decoded from the timeline's sRGB on load).
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "fractal/distance_estimator.h"

namespace fracaleido::scene {

struct CameraState {
  glm::vec3 position{0, 0, 4};
  glm::vec3 lookAt{0, 0, 0};
  glm::vec3 up{0, 1, 0};
  float fovDegrees = 60;   // vertical field of view, 0 < fov < 180
  float rollDegrees = 0;   // about the view axis, counter-clockwise as seen by the camera
};

struct MarchState {
  int maxSteps = 200;
  float maxDistance = 0;  // resolved: `auto` is |camera position| + 25
  float detail = 1.0f;    // higher = finer
  int samples = 1;
};

struct LightState {
  glm::vec3 direction{-0.57735f, -0.57735f, -0.57735f};  // unit; the direction light travels
  glm::vec3 color{1, 1, 1};
  float intensity = 1;
};

struct ShadingState {
  float ambient = 0.2f;
  float diffuse = 0.8f;
  float specular = 0.0f;
  float shininess = 4.0f;
};

enum class ColoringMode { Solid, OrbitTrap };

struct ColoringState {
  ColoringMode mode = ColoringMode::OrbitTrap;
  glm::vec3 colors[3] = {{1, 0.3f, 0.1f}, {0.2f, 0.8f, 0.3f}, {0.1f, 0.3f, 1}};  // linear
  glm::vec3 solid{0.8f, 0.8f, 0.8f};                                             // linear
};

struct AoState {
  bool enabled = true;
  float radius = 0.1f;
  int directions = 8;
  int steps = 6;
  float strength = 1;
};

struct FrameState {
  double timeSeconds = 0;
  int frame = 0;
  glm::ivec2 resolution{1280, 720};
  fractal::FractalParams fractal;
  CameraState camera;
  MarchState march;
  LightState light;
  ShadingState shading;
  ColoringState coloring;
  AoState ao;
  glm::vec3 background{0, 0, 0};  // linear
  float exposure = 0;             // stops
};

}  // namespace fracaleido::scene
