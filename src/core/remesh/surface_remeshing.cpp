#include "remesh/surface_remeshing.h"

#include "remesh/restricted_triangulation.h"

namespace ccbn {

Remesh remesh_from_points(const SurfaceMesh& mesh, const std::vector<Vec3>& points, const std::vector<double>& weights,
                          const std::vector<double>& targets) {
    RestrictedTriangulation rrt = restricted_triangulation(mesh, points, weights);
    Remesh remesh;
    remesh.positions = std::move(rrt.positions);
    remesh.triangles = std::move(rrt.triangles);
    remesh.outvoted = rrt.outvoted;
    remesh.split_orientation = rrt.split_orientation;
    remesh.measures = measure_remesh(mesh, remesh.positions, remesh.triangles, targets);
    return remesh;
}

}  // namespace ccbn
