#include "render/sample_pattern.h"

#include <cmath>
#include <cstdint>

#include "core/errors.h"

namespace fracaleido::render {
namespace {

// Van der Corput: the bits of i mirrored about the binary point (1 -> 0.5, 2 -> 0.25, 3 -> 0.75).
float radicalInverse2(uint32_t i) {
  uint32_t bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return static_cast<float>(static_cast<double>(bits) / 4294967296.0);
}

}  // namespace

std::vector<glm::vec2> samplePositions(int count) {
  if (count < 1) throw InternalError("samplePositions: " + std::to_string(count) + " samples");
  const float n = static_cast<float>(count);
  std::vector<glm::vec2> positions;
  for (int i = 0; i < count; ++i) {
    const float y = radicalInverse2(static_cast<uint32_t>(i)) + 0.5f / n;
    positions.emplace_back((static_cast<float>(i) + 0.5f) / n, y - std::floor(y));
  }
  return positions;
}

}  // namespace fracaleido::render
