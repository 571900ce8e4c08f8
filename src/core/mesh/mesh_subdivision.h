#pragma once
// Midpoint subdivision: every triangle split into four at its edge
// midpoints, the surface unchanged (no smoothing), the density interpolated.
// For test meshes of a million faces made reproducibly from a real one.
#include "mesh/surface_mesh.h"

namespace ccbn {

/// `levels` rounds of 1-to-4 splits (4^levels times the triangles); edge
/// midpoints are shared between the triangles of an edge.
SurfaceMesh subdivided(const SurfaceMesh& mesh, int levels);

}  // namespace ccbn
