#pragma once
// Triangles as the CGAL halfedge mesh its Polygon Mesh Processing takes
// (the Hausdorff distance, the isotropic remesher). Only the .cpp files of
// those two include this: CGAL stays out of the other headers.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

/// Orients the triangles as a soup first, which splits the vertices where
/// they do not form a manifold (no point of the surface moves); triangles
/// with a repeated corner are left out.
CgalMesh cgal_surface_mesh(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles);

}  // namespace ccbn
