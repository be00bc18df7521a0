#pragma once
// The shade pass's output images (shaders/shade.comp, after the last sample) -> FrameBuffers
// planes (internal to engine/render). Each span holds width * height tightly packed rgba32f
// texels, as Commands::copyImageToBuffer leaves them.
#include <span>

#include "core/frame_buffers.h"

namespace fracaleido::render {

struct OutputTexels {
  std::span<const float> color;    // rgb premultiplied, a coverage
  std::span<const float> albedo;   // rgb albedo, w AO
  std::span<const float> surface;  // x front-most depth, y steps
  std::span<const float> normal;   // xyz
  std::span<const float> trap;     // xyz
};

// Fills every plane of `out` except `background`; out.width and out.height must be set.
void unpackOutputs(const OutputTexels& texels, FrameBuffers& out);

}  // namespace fracaleido::render
