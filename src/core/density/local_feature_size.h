#pragma once
// The local feature size at the mesh vertices: the distance to the medial
// axis, approximated by the distance to the nearest Voronoi pole of the mesh
// vertices (Amenta and Bern 1999). A vertex's poles are the farthest
// vertices of its Voronoi cell on either side of the surface (CGAL's 3D
// Delaunay triangulation); they lie near the medial axis when the surface
// is well sampled. A sphere of radius r has lfs = r everywhere.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

/// One value per mesh vertex, positive (a tiny floor where poles coincide
/// with vertices, e.g. on sharp edges).
std::vector<double> local_feature_size(const SurfaceMesh& mesh);

}  // namespace ccbn
