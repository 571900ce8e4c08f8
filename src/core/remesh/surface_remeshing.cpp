#include "remesh/surface_remeshing.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "remesh/points_on_curves.h"
#include "remesh/restricted_triangulation.h"

namespace ccbn {
namespace {

// Multiplies the density by `factor` within `radius` of every serious repair (by
// straight distance: a thin part's two sides both get it).
std::vector<DensityRaise> raise_density_at_repairs(SurfaceMesh& mesh, const RemeshRepairs& repairs, int round,
                                                   double radius, double factor) {
    std::vector<DensityRaise> raised;
    std::vector<char> hit(mesh.vertex_count(), 0);
    for (const RemeshRepair& repair : repairs.log) {
        if (!repair.serious) continue;
        raised.push_back({round, repair.where, radius, factor});
        for (int v = 0; v < mesh.vertex_count(); ++v)
            if ((mesh.positions[v] - repair.where).norm() <= radius) hit[v] = 1;
    }
    for (int v = 0; v < mesh.vertex_count(); ++v)
        if (hit[v]) mesh.density[v] *= factor;
    return raised;
}

// Kept topology first, then fewer serious repairs, then fewer repairs.
bool better(const Remesh& a, const Remesh& b) {
    if (a.measures.topology_kept() != b.measures.topology_kept()) return a.measures.topology_kept();
    if (a.repairs.serious() != b.repairs.serious()) return a.repairs.serious() < b.repairs.serious();
    return a.repairs.total() < b.repairs.total();
}

}  // namespace

FeatureCurves remesh_features(const SurfaceMesh& mesh, const FeatureCurves& curves) {
    std::vector<std::pair<int, int>> edges;
    for (const auto& e : curves.edges) edges.emplace_back(e[0], e[1]);
    for (const auto& e : boundary_edges(mesh)) edges.emplace_back(e[0], e[1]);
    if (edges.size() == curves.edges.size()) return curves;
    return feature_curves_from_edges(mesh, edges, "remesh", [](size_t) { return std::string(); });
}

Remesh remesh_from_points(const SurfaceMesh& mesh, const std::vector<Vec3>& points, const std::vector<double>& weights,
                          const std::vector<double>& targets, const FeatureCurves& features) {
    const RestrictedTriangulation rrt = restricted_triangulation(mesh, points, weights, features);
    std::vector<char> on_boundary(points.size(), 0), on_curve(points.size(), 0);
    const std::vector<EdgePoint> boundary = points_on_edges(mesh, points, boundary_edges(mesh));
    const std::vector<EdgePoint> curve = points_on_edges(mesh, points, features.edges);
    for (size_t i = 0; i < points.size(); ++i) on_boundary[i] = boundary[i].edge >= 0, on_curve[i] = on_boundary[i] || curve[i].edge >= 0;
    Remesh remesh;
    remesh.positions = points;
    remesh.outvoted = rrt.outvoted;
    remesh.split_orientation = rrt.split_orientation;
    remesh.cells_in_pieces = rrt.cells_in_pieces;
    remesh.off_main = rrt.off_main;
    remesh.triangles = repaired_triangulation(points, rrt.triangles, on_boundary, on_curve, remesh.repairs);
    remesh.measures = measure_remesh(mesh, remesh.positions, remesh.triangles, targets, rrt.capacity, features);
    return remesh;
}

RemeshRun remesh_surface(const SurfaceMesh& mesh, SampleRequest request, const SampleProgress& progress, int max_rounds) {
    request.features = std::make_shared<const FeatureCurves>(
        remesh_features(mesh, request.features ? *request.features : FeatureCurves()));
    const double spacing = std::sqrt(surface_area(mesh) / std::max(1, request.n));
    RemeshRun best, run;
    run.mesh = mesh;
    for (int round = 0; round <= max_rounds; ++round) {
        run.sample = sample_surface(run.mesh, request, progress);
        run.remesh = remesh_from_points(run.mesh, run.sample.points, run.sample.weights, run.sample.targets, *request.features);
        if (round == 0 || better(run.remesh, best.remesh)) best = run;
        if (run.remesh.measures.topology_kept() && run.remesh.repairs.serious() == 0) break;
        if (!run.sample.converged) break;  // stopped (Ctrl-C, a callback) or stuck: no more rounds
        const auto raised = raise_density_at_repairs(run.mesh, run.remesh.repairs, round + 1, 3 * spacing, 2);
        run.raised.insert(run.raised.end(), raised.begin(), raised.end());
    }
    return best;
}

}  // namespace ccbn
