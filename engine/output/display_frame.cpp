#include "output/display_frame.h"

#include <algorithm>

#include "core/errors.h"

namespace fracaleido::output {

DisplayFrame toDisplayFrame(const FrameBuffers& frame, glm::vec3 backgroundLinear, const DisplayTransform& transform) {
  if (!transform.encode)
    throw InternalError("internal error: a display-referred output was asked for without a display transform");
  DisplayFrame display{frame.width, frame.height, std::vector<float>(frame.pixelCount() * 3)};
  // A per-pixel background plane (a gradient) when the renderer made one, else the uniform colour.
  const bool perPixel = frame.background.size() == frame.pixelCount() * 3;
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    const float* px = &frame.rgba[4 * i];
    const float* behind = perPixel ? &frame.background[3 * i] : &backgroundLinear[0];
    const float uncovered = 1.0f - std::clamp(px[3], 0.0f, 1.0f);
    for (size_t c = 0; c < 3; ++c) display.rgb[3 * i + c] = px[c] + uncovered * behind[c];
  }
  transform.encode(display.rgb);
  return display;
}

}  // namespace fracaleido::output
