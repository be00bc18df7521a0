#pragma once
// What a rendered frame hands to its sinks: plain float planes, row-major, top row first.
// With anti-aliasing (render.samples > 1) the colour-like planes are averages over a pixel's
// samples and the data-like ones come from its front-most hit (docs/shading.md, "AOVs").
#include <cstddef>
#include <vector>

namespace fracaleido {

struct FrameBuffers {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;    // scene-linear RGB premultiplied by A; A = coverage. 4 per pixel. Average.
  std::vector<float> depth;   // camera-space depth along the view axis; +inf where nothing was hit. Front-most.
  std::vector<float> normal;  // world-space unit normal, 3 per pixel; 0 where nothing was hit. Front-most.
  std::vector<float> steps;   // march steps taken, 1 per pixel. Average.
  std::vector<float> ao;      // ambient occlusion, 1 = unoccluded (also where nothing was hit). Average.
  std::vector<float> albedo;  // linear surface colour before lighting, 3 per pixel; 0 on a miss. Average.
  std::vector<float> trap;    // orbit-trap weights, or the trap distance in the first of 3; 0 on a miss. Front-most.
  // Scene-linear colour behind the fractal, 3 per pixel: display outputs composite RGB over
  // it (rgb + (1 - A) * background); the EXR's RGB never contains it. Filled for a gradient;
  // empty for a uniform background, which the sinks take from the frame's colour instead.
  std::vector<float> background;

  size_t pixelCount() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

}  // namespace fracaleido
