#include "render/tiles.h"

#include <algorithm>

#include "core/errors.h"

namespace fracaleido::render {

std::vector<glm::ivec4> splitIntoTiles(glm::ivec2 resolution, int tileSize) {
  if (tileSize < 1) throw InternalError("tile size must be at least 1, got " + std::to_string(tileSize));
  std::vector<glm::ivec4> tiles;
  for (int y = 0; y < resolution.y; y += tileSize)
    for (int x = 0; x < resolution.x; x += tileSize)
      tiles.emplace_back(x, y, std::min(tileSize, resolution.x - x), std::min(tileSize, resolution.y - y));
  return tiles;
}

}  // namespace fracaleido::render
