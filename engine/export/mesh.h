#pragma once
// A triangle mesh as the exporters write it: indexed, counter-clockwise seen from outside.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace fracaleido::exporting {

struct Mesh {
  std::vector<glm::vec3> positions;  // world units, our world's axes
  std::vector<glm::vec3> normals;    // unit, outward (empty until computed)
  std::vector<glm::vec3> colors;     // linear albedo 0..1 (empty until computed)
  std::vector<uint32_t> indices;     // three per triangle

  size_t triangles() const { return indices.size() / 3; }
};

// Edges used by exactly two triangles, by one (an open border) and by more (where two sheets
// touch), counted over undirected edges: docs/export.md's manifold figure.
struct EdgeCounts {
  size_t shared = 0;   // exactly two faces
  size_t border = 0;   // one face
  size_t crowded = 0;  // three or more
};
EdgeCounts countEdges(const std::vector<uint32_t>& indices);

// Merges vertices at the same point (where two voxels' vertices met on a crease of the fractal's
// folds) and removes the triangles that collapse with them; the neighbours of a collapsed
// triangle then share its remaining edge, so the mesh stays closed. Keeps each merged vertex's
// first normal and colour; unused vertices are dropped.
void weldCoincidentVertices(Mesh& mesh);

// The smallest box holding every vertex (min, max); (0, 0) for an empty mesh.
std::pair<glm::vec3, glm::vec3> bounds(const Mesh& mesh);

}  // namespace fracaleido::exporting
