#include "remesh/remesh_measures.h"

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>

#include "mesh/mesh_topology.h"
#include "remesh/points_on_curves.h"
#include "spatial/surface_projector.h"
#include <unordered_set>

namespace ccbn {
namespace {

std::vector<double> density_at_points(const SurfaceMesh& input, const std::vector<Vec3>& points) {
    const SurfaceProjector projector(input);
    const std::vector<SurfacePoint> located = projector.closest_all(points);
    std::vector<double> rho(points.size());
    for (size_t i = 0; i < points.size(); ++i) rho[i] = density_at(input, located[i].triangle, located[i].position);
    return rho;
}

void measure_shares(const SurfaceMesh& input, const std::vector<Vec3>& positions,
                    const std::vector<Triangle>& triangles, const std::vector<double>& targets, RemeshMeasures& m) {
    const std::vector<double> rho = density_at_points(input, positions);
    std::vector<double> share(positions.size(), 0.0);
    for (const Triangle& t : triangles) {
        const double third = (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]).norm() / 6;
        for (int k = 0; k < 3; ++k) share[t[k]] += third * rho[t[k]];
    }
    double total_share = 0, total_target = 0;
    for (size_t i = 0; i < share.size(); ++i) total_share += share[i], total_target += targets.empty() ? 1 : targets[i];
    double sum = 0;
    for (size_t i = 0; i < share.size(); ++i) {
        const double target = (targets.empty() ? 1 : targets[i]) / total_target;
        const double deviation = std::abs(share[i] / total_share - target) / target;
        m.max_share_deviation = std::max(m.max_share_deviation, deviation);
        sum += deviation;
    }
    m.mean_share_deviation = share.empty() ? 0 : sum / share.size();
}

double max_cell_deviation(const std::vector<double>& capacity, const std::vector<double>& targets) {
    if (capacity.empty()) return NAN;  // not a sample: no cells
    double total_capacity = 0, total_target = 0;
    for (size_t i = 0; i < capacity.size(); ++i) total_capacity += capacity[i], total_target += targets.empty() ? 1 : targets[i];
    double worst = 0;
    for (size_t i = 0; i < capacity.size(); ++i) {
        const double target = (targets.empty() ? 1 : targets[i]) * total_capacity / total_target;
        worst = std::max(worst, std::abs(capacity[i] - target) / target);
    }
    return worst;
}

void measure_features(const SurfaceMesh& input, const FeatureCurves& features, const std::vector<Vec3>& positions,
                      const std::vector<Triangle>& triangles, RemeshMeasures& m) {
    if (features.empty()) return;
    std::unordered_set<std::uint64_t> edges;
    for (const Triangle& t : triangles)
        for (int k = 0; k < 3; ++k) edges.insert(undirected_edge_key(t[k], t[(k + 1) % 3]));
    // The point at each curve vertex, if one is there (a corner's point is
    // listed under one of its curves only; the others take it from here).
    const double tolerance = 1e-9 * bounding_diagonal(input);
    const std::vector<EdgePoint> on = points_on_edges(input, positions, features.edges);
    std::vector<int> point_at(input.vertex_count(), -1);
    for (int i = 0; i < static_cast<int>(positions.size()); ++i)
        if (on[i].edge >= 0)
            for (int v : features.edges[on[i].edge])
                if ((positions[i] - input.positions[v]).norm() <= tolerance) point_at[v] = i;
    std::vector<std::vector<int>> along = points_along_curves(input, features, positions);
    for (size_t c = 0; c < along.size(); ++c) {
        std::vector<int>& list = along[c];
        const FeatureCurve& curve = features.curves[c];
        const int first = point_at[curve.vertices.front()], last = point_at[curve.vertices.back()];
        if (!curve.closed && first >= 0 && (list.empty() || list.front() != first)) list.insert(list.begin(), first);
        if (!curve.closed && last >= 0 && list.back() != last) list.push_back(last);
        const size_t pairs = curve.closed ? list.size() : list.size() - (list.empty() ? 0 : 1);
        for (size_t k = 0; k < pairs && list.size() >= 2; ++k) {
            const int a = list[k], b = list[(k + 1) % list.size()];
            ++m.feature_segments;
            if (edges.count(undirected_edge_key(a, b))) ++m.feature_segments_kept;
            else m.segments_missing.push_back(0.5 * (positions[a] + positions[b]));
        }
    }
    for (int corner : features.corners) {
        ++m.corners;
        m.corners_kept += point_at[corner] >= 0;
    }
}

}  // namespace

bool RemeshMeasures::topology_kept() const {
    return output.manifold() && output.oriented() && input.manifold() == output.manifold() &&
           output.components == input.components && output.boundary_loops == input.boundary_loops &&
           output.genus == input.genus && output.isolated_vertices == 0;
}

RemeshMeasures measure_remesh(const SurfaceMesh& input, const std::vector<Vec3>& positions,
                              const std::vector<Triangle>& triangles, const std::vector<double>& targets,
                              const std::vector<double>& capacity, const FeatureCurves& features) {
    RemeshMeasures m;
    m.input = surface_topology(input.positions, input.triangles);
    m.output = surface_topology(positions, triangles);
    m.quality = triangle_quality(positions, triangles);
    m.diagonal = bounding_diagonal(input);
    if (triangles.empty()) m.hausdorff = {NAN, NAN};  // too few points for a triangle
    else m.hausdorff = hausdorff_distance(input.positions, input.triangles, positions, triangles, 1e-3 * m.diagonal);
    m.max_cell_deviation = max_cell_deviation(capacity, targets);
    measure_shares(input, positions, triangles, targets, m);
    measure_features(input, features, positions, triangles, m);
    return m;
}

}  // namespace ccbn
