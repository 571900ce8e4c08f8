#include "remesh/surface_remeshing.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "mesh/mesh_edges.h"
#include "remesh/restricted_triangulation.h"
#include "spatial/surface_projector.h"

namespace ccbn {
namespace {

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 e = b - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * e)).norm();
}

// A point is on the boundary when it lies on a boundary edge at a corner of
// its nearest triangle (the sampler puts boundary points on the edges).
std::vector<char> points_on_boundary(const SurfaceMesh& mesh, const std::vector<Vec3>& points) {
    std::vector<std::vector<MeshEdge>> boundary_at(mesh.vertex_count());
    bool any = false;
    for (const auto& [edge, triangles] : edge_triangles(mesh))
        if (triangles.size() == 1) boundary_at[edge.first].push_back(edge), boundary_at[edge.second].push_back(edge), any = true;
    std::vector<char> on(points.size(), 0);
    if (!any) return on;
    const double tolerance = 1e-9 * bounding_diagonal(mesh);
    const SurfaceProjector projector(mesh);
    const std::vector<SurfacePoint> nearest = projector.closest_all(points);
    for (size_t i = 0; i < points.size(); ++i)
        for (int v : mesh.triangles[nearest[i].triangle])
            for (const MeshEdge& e : boundary_at[v])
                if (distance_to_segment(points[i], mesh.positions[e.first], mesh.positions[e.second]) <= tolerance) on[i] = 1;
    return on;
}

}  // namespace

FeatureCurves remesh_features(const SurfaceMesh& mesh, const FeatureCurves& curves) {
    std::vector<std::pair<int, int>> edges;
    for (const auto& e : curves.edges) edges.emplace_back(e[0], e[1]);
    for (const auto& [edge, triangles] : edge_triangles(mesh))
        if (triangles.size() == 1) edges.push_back(edge);
    if (edges.size() == curves.edges.size()) return curves;
    return feature_curves_from_edges(mesh, edges, "remesh", [](size_t) { return std::string(); });
}

Remesh remesh_from_points(const SurfaceMesh& mesh, const std::vector<Vec3>& points, const std::vector<double>& weights,
                          const std::vector<double>& targets) {
    const RestrictedTriangulation rrt = restricted_triangulation(mesh, points, weights);
    Remesh remesh;
    remesh.positions = points;
    remesh.outvoted = rrt.outvoted;
    remesh.split_orientation = rrt.split_orientation;
    remesh.cells_in_pieces = rrt.cells_in_pieces;
    remesh.off_main = rrt.off_main;
    remesh.triangles = repaired_triangulation(points, rrt.triangles, points_on_boundary(mesh, points), remesh.repairs);
    remesh.measures = measure_remesh(mesh, remesh.positions, remesh.triangles, targets, rrt.capacity);
    return remesh;
}

}  // namespace ccbn
