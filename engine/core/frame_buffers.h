#pragma once
// What a rendered frame hands to its sinks: plain float planes, row-major, top row first.
// With anti-aliasing (render.samples > 1) the colour is an average over a pixel's samples;
// each AOV plane combines them by its row's rule (core/aovs.h; docs/shading.md, "AOVs").
#include <array>
#include <cstddef>
#include <vector>

#include "core/aovs.h"

namespace fracaleido {

struct FrameBuffers {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // scene-linear RGB premultiplied by A; A = coverage. 4 per pixel. Average.
  // One plane per row of kAovs (aovs[aov::kDepth] is Z, ...): kAovs[i].components() floats a
  // pixel, interleaved; what each holds is the row's meaning. An empty plane: the frame has no
  // such AOV (a frame rendered without AOVs, render::RendererOptions::aovs, has none).
  std::array<std::vector<float>, kAovs.size()> aovs;
  // Scene-linear colour behind the fractal, 3 per pixel: display outputs composite RGB over
  // it (rgb + (1 - A) * background); the EXR's RGB never contains it. Filled for a gradient;
  // empty for a uniform background, which the sinks take from the frame's colour instead.
  std::vector<float> background;

  size_t pixelCount() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

}  // namespace fracaleido
