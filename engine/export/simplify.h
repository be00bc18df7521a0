#pragma once
// Fewer triangles for the same shape, through meshoptimizer (Debian's libmeshoptimizer-dev):
// edge collapses under a quadric error bound, then the vertices no triangle uses dropped.
#include "export/mesh.h"

namespace fracaleido::exporting {

// Keeps about `ratio` (0 < ratio <= 1) of the triangles, moving the surface by at most
// `maxError` world units; stops earlier where that bound would be broken. Normals and colours
// follow their vertices. Returns the triangles kept.
size_t simplifyMesh(Mesh& mesh, float ratio, float maxError);

}  // namespace fracaleido::exporting
