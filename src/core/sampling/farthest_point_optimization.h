#pragma once
// Farthest point optimization (FPO, Schloemer, Heck and Deussen 2011) on a
// triangle mesh, a baseline of the paper's Section 5: each point in turn
// moves to the centre of the largest empty circle of its neighbours, which
// never lowers the smallest distance; sweeps repeat until that distance
// stops growing. On the surface the neighbours are those of the restricted
// Delaunay triangulation (the Voronoi cells' adjacency), the circle is found
// in the point's tangent plane (the Delaunay triangulation of its ring,
// CGAL) and the new place is projected back onto the mesh.
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct FpoParams {
    int max_sweeps = 100;
    double min_gain = 1e-3;  ///< stop once a sweep raises neither the smallest nor the mean distance by this, relatively
};

struct FpoResult {
    std::vector<Vec3> points;
    std::vector<int> triangle;           ///< each point's mesh triangle
    std::vector<double> min_distance;    ///< the smallest distance (scaled by the density) before each sweep and at the end
    int sweeps = 0;
};

/// With a density, distances are measured in local units: d sqrt(rho / rho_mean).
/// progress(sweep, smallest distance) after every sweep.
FpoResult farthest_point_optimization(const SurfaceMesh& mesh, const std::vector<Vec3>& initial,
                                      const FpoParams& params = {},
                                      const std::function<void(int, double)>& progress = {});

}  // namespace ccbn
