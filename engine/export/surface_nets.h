#pragma once
// The band's surface as triangles: dual contouring with the mass-point vertex (surface nets).
// One vertex per voxel where the field changes sign, at the mean of the crossings on its edges
// (linear along each edge); for every voxel edge that crosses, a quad of the four voxels around
// it, split along its shorter diagonal. Vertices are shared by construction (the mesh is welded).
// No case table: the mesh is watertight wherever the band holds both sides of the surface.
#include "export/mesh.h"
#include "export/narrow_band.h"

namespace fracaleido::exporting {

struct SurfaceStats {
  size_t openQuads = 0;  // crossing edges whose four voxels are not all in the band (at the bounds)
};

Mesh extractSurface(const Band& band, SurfaceStats* stats = nullptr);

}  // namespace fracaleido::exporting
