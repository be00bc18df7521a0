#pragma once
// The colour behind the fractal, per pixel (FrameBuffers::background): the timeline's
// vertical gradient in screen space (top row -> bottom row, linear interpolation in
// scene-linear values at each row's centre), or its uniform colour everywhere. The renderer
// makes the plane for a gradient only.
#include <vector>

#include "scene/frame_state.h"

namespace fracaleido::render {

// 3 floats per pixel, row-major, top row first, for frame.resolution.
std::vector<float> backgroundPlane(const scene::FrameState& frame);

}  // namespace fracaleido::render
