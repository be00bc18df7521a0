#include "render/background.h"

#include <cstddef>

namespace fracaleido::render {

std::vector<float> backgroundPlane(const scene::FrameState& frame) {
  const auto width = static_cast<size_t>(frame.resolution.x), height = static_cast<size_t>(frame.resolution.y);
  const glm::vec3 top = frame.background, bottom = frame.backgroundBottom.value_or(frame.background);
  std::vector<float> plane(3 * width * height);
  for (size_t y = 0; y < height; ++y) {
    const float f = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
    const glm::vec3 colour = top + (bottom - top) * f;
    for (size_t x = 0; x < width; ++x)
      for (size_t c = 0; c < 3; ++c) plane[3 * (y * width + x) + c] = colour[static_cast<int>(c)];
  }
  return plane;
}

}  // namespace fracaleido::render
