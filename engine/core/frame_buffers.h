#pragma once
// What a rendered frame hands to its sinks: plain float planes, row-major, top row first.
#include <cstddef>
#include <vector>

namespace fracaleido {

struct FrameBuffers {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;    // scene-linear RGB premultiplied by A; A = coverage. 4 per pixel.
  std::vector<float> depth;   // camera-space depth along the view axis; +inf where nothing was hit.
  std::vector<float> normal;  // world-space unit normal, 3 per pixel; 0 where nothing was hit.
  std::vector<float> steps;   // march steps taken, 1 per pixel.

  size_t pixelCount() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

}  // namespace fracaleido
