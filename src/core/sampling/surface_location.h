#pragma once
// Where a sample lies on the mesh: its triangle and barycentric coordinates,
// the form renderers, texture lookups and differentiable pipelines take.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

/// (l0, l1, l2) of p's projection onto triangle t's plane: p = l0 a + l1 b +
/// l2 c for a point of the triangle, l0 = 1 - l1 - l2. A degenerate triangle
/// gives its first corner (1, 0, 0).
Vec3 barycentric_coordinates(const SurfaceMesh& mesh, int t, const Vec3& p);

/// The same for every point on its triangle.
std::vector<Vec3> barycentric_coordinates(const SurfaceMesh& mesh, const std::vector<int>& triangles,
                                          const std::vector<Vec3>& points);

}  // namespace ccbn
