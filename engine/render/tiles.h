#pragma once
// How the march pass cuts a frame into bounded pieces of work.
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace fracaleido::render {

// Tiles covering a width x height image, row by row from the top-left: (x, y, w, h) with
// w, h <= tileSize (smaller at the right and bottom edges). tileSize >= 1.
std::vector<glm::ivec4> splitIntoTiles(glm::ivec2 resolution, int tileSize);

}  // namespace fracaleido::render
