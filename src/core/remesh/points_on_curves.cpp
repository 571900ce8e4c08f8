#include "remesh/points_on_curves.h"

#include <algorithm>
#include <numeric>

#include "mesh/mesh_edges.h"
#include "spatial/surface_projector.h"

namespace ccbn {

std::vector<std::array<int, 2>> boundary_edges(const SurfaceMesh& mesh) {
    std::vector<std::array<int, 2>> edges;
    for (const auto& [edge, triangles] : edge_triangles(mesh))
        if (triangles.size() == 1) edges.push_back({edge.first, edge.second});
    return edges;
}

// Only the edges at a corner of the point's nearest triangle can hold it.
std::vector<EdgePoint> points_on_edges(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                       const std::vector<std::array<int, 2>>& edges) {
    std::vector<EdgePoint> on(points.size());
    if (edges.empty() || points.empty()) return on;
    std::vector<std::vector<int>> edges_at(mesh.vertex_count());
    for (int e = 0; e < static_cast<int>(edges.size()); ++e)
        edges_at[edges[e][0]].push_back(e), edges_at[edges[e][1]].push_back(e);
    const double tolerance = 1e-9 * bounding_diagonal(mesh);
    const SurfaceProjector projector(mesh);
    const std::vector<SurfacePoint> nearest = projector.closest_all(points);
    for (size_t i = 0; i < points.size(); ++i)
        for (int v : mesh.triangles[nearest[i].triangle])
            for (int e : edges_at[v]) {
                const Vec3 &a = mesh.positions[edges[e][0]], d = mesh.positions[edges[e][1]] - a;
                const double t = std::clamp((points[i] - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
                if (on[i].edge < 0 && (points[i] - (a + t * d)).norm() <= tolerance) on[i] = {e, t};
            }
    return on;
}

std::vector<std::vector<int>> points_along_curves(const SurfaceMesh& mesh, const FeatureCurves& curves,
                                                  const std::vector<Vec3>& points) {
    const std::vector<EdgePoint> on = points_on_edges(mesh, points, curves.edges);
    // The flattened edges run along each curve in order: edge e of curve c is
    // its (e - first[c])-th, so (e, along) orders the points along the curve.
    std::vector<std::vector<int>> along(curves.curves.size());
    for (int i = 0; i < static_cast<int>(points.size()); ++i)
        if (on[i].edge >= 0) along[curves.edge_curve[on[i].edge]].push_back(i);
    for (auto& list : along)
        std::sort(list.begin(), list.end(), [&](int x, int y) {
            if (on[x].edge != on[y].edge) return on[x].edge < on[y].edge;
            return on[x].along != on[y].along ? on[x].along < on[y].along : x < y;
        });
    return along;
}

}  // namespace ccbn
