#include "remesh/facing_power_diagram.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <tbb/parallel_for.h>

#include "mesh/mesh_edges.h"
#include "rpd/clip_polygon.h"
#include "rpd/polygon_integrals.h"
#include "spatial/point_tree.h"
#include "spatial/surface_projector.h"
#include "util/disjoint_sets.h"

namespace ccbn {
namespace {

/// The triangles each point lies on: its nearest one, and the others at the
/// edge or corner it sits on (points on a feature curve face both ways).
std::vector<std::vector<int>> triangles_under_points(const SurfaceMesh& mesh, const std::vector<Vec3>& points) {
    std::vector<std::vector<int>> triangles_at(mesh.vertex_count());
    for (int t = 0; t < mesh.triangle_count(); ++t)
        for (int v : mesh.triangles[t]) triangles_at[v].push_back(t);
    const double tolerance = 1e-9 * bounding_diagonal(mesh);
    const SurfaceProjector projector(mesh);
    const std::vector<SurfacePoint> located = projector.closest_all(points);
    std::vector<std::vector<int>> under(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const int t = located[i].triangle;
        under[i].push_back(t);
        for (int v : mesh.triangles[t]) {
            const Vec3& a = mesh.positions[v];
            for (int u : triangles_at[v]) {
                if (std::find(under[i].begin(), under[i].end(), u) != under[i].end()) continue;
                // u holds the point when the point lies on a corner or an edge of u at v.
                bool holds = (points[i] - a).norm() <= tolerance;
                for (int w : mesh.triangles[u]) {
                    if (w == v || holds) continue;
                    const Vec3 e = mesh.positions[w] - a;
                    const double s = std::clamp((points[i] - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
                    holds = (points[i] - (a + s * e)).norm() <= tolerance;
                }
                if (holds) under[i].push_back(u);
            }
        }
    }
    return under;
}

/// Per triangle, its patch: triangles joined across edges that are not on a curve.
std::vector<int> feature_patches(const SurfaceMesh& mesh, const FeatureCurves& features) {
    std::vector<std::array<int, 2>> cut = features.edges;
    for (auto& e : cut) e = {std::min(e[0], e[1]), std::max(e[0], e[1])};
    std::sort(cut.begin(), cut.end());
    DisjointSets patches(mesh.triangle_count());
    for (const auto& [edge, triangles] : edge_triangles(mesh)) {
        if (std::binary_search(cut.begin(), cut.end(), std::array<int, 2>{edge.first, edge.second})) continue;
        for (size_t k = 1; k < triangles.size(); ++k) patches.join(triangles[k], triangles[0]);
    }
    std::vector<int> patch(mesh.triangle_count());
    for (int t = 0; t < mesh.triangle_count(); ++t) patch[t] = patches.find(t);
    return patch;
}

struct TrianglePieces {
    std::vector<CellPiece> pieces;  ///< first_vertex into points
    std::vector<Vec3> points;
    std::vector<int> labels;
};

class FacingClipper {
public:
    FacingClipper(const SurfaceMesh& mesh, const std::vector<Vec3>& positions, const std::vector<Vec3>& sites,
                  const std::vector<double>& weights, const std::vector<std::vector<int>>& under,
                  const std::vector<int>& patch, double min_dot)
        : mesh_(mesh), positions_(positions), sites_(sites), weights_(weights), under_(under), patch_(patch),
          min_dot_(min_dot), tree_(sites), max_weight_(*std::max_element(weights.begin(), weights.end())) {
        double area = 0;
        for (int t = 0; t < mesh.triangle_count(); ++t) area += triangle_area(mesh, t);
        spacing_ = std::sqrt(area / static_cast<double>(sites.size()));
    }

    /// The pieces of triangle t: the allowed points near it, each clipped by
    /// all the others; the search widens until every piece is certified
    /// (no point beyond the search can cut it) and the pieces fill t.
    TrianglePieces clip(int t) const {
        const Vec3 normal = triangle_normal(mesh_, t);
        const Vec3 centre = (positions_[mesh_.triangles[t][0]] + positions_[mesh_.triangles[t][1]] +
                             positions_[mesh_.triangles[t][2]]) / 3;
        double reach = 0;
        for (int v : mesh_.triangles[t]) reach = std::max(reach, (positions_[v] - centre).norm());
        const double area = triangle_area(mesh_, t);
        for (double radius = reach + 3 * spacing_;; radius *= 2) {
            std::vector<int> allowed;
            for (const auto& [j, squared] : tree_.within(centre, radius))
                if (may_own(j, t, normal)) allowed.push_back(j);
            const bool everything = radius > 1e3 * (reach + spacing_) * static_cast<double>(sites_.size());
            TrianglePieces out;
            if (clip_all(t, centre, radius, allowed, area, out) || everything) return out;
        }
    }

private:
    /// Point j lies on a triangle of t's patch that faces t's way.
    bool may_own(int j, int t, const Vec3& normal) const {
        for (int u : under_[j])
            if (patch_[u] == patch_[t] && triangle_normal(mesh_, u).dot(normal) >= min_dot_) return true;
        return false;
    }

    bool clip_all(int t, const Vec3& centre, double radius, const std::vector<int>& allowed, double area,
                  TrianglePieces& out) const {
        ClipPolygon buffers[2];
        double covered = 0;
        for (int s : allowed) {
            ClipPolygon* front = &buffers[0];
            ClipPolygon* back = &buffers[1];
            front->assign_triangle(mesh_, positions_, t);
            const Vec3& xs = sites_[s];
            for (int j : allowed) {
                if (j == s || !clip_by_bisector(*front, xs, weights_[s], sites_[j], weights_[j], j, *back)) continue;
                std::swap(front, back);
                if (front->empty()) break;
            }
            if (front->empty()) continue;
            // Certified: pow_j - pow_s >= (|e| - R)^2 - R^2 - (w_j - w_s) >= 0 for
            // every piece point when |e| >= R + sqrt(R^2 + w_max - w_s).
            double piece_reach = 0;
            for (int k = 0; k < front->count; ++k) piece_reach = std::max(piece_reach, (front->points[k] - xs).norm());
            const double safe = piece_reach + std::sqrt(piece_reach * piece_reach + std::max(0.0, max_weight_ - weights_[s]));
            if ((xs - centre).norm() + safe > radius) return false;
            covered += polygon_area(front->points.data(), front->count);
            out.pieces.push_back({s, t, static_cast<int>(out.points.size()), front->count});
            out.points.insert(out.points.end(), front->points.begin(), front->points.begin() + front->count);
            out.labels.insert(out.labels.end(), front->edge_label.begin(), front->edge_label.begin() + front->count);
        }
        return covered >= area * (1 - 1e-9);
    }

    const SurfaceMesh& mesh_;
    const std::vector<Vec3>& positions_;
    const std::vector<Vec3>& sites_;
    const std::vector<double>& weights_;
    const std::vector<std::vector<int>>& under_;
    const std::vector<int>& patch_;
    double min_dot_;
    PointTree tree_;
    double max_weight_;
    double spacing_ = 0;
};

}  // namespace

RestrictedPowerDiagram facing_power_diagram(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                            const std::vector<double>& weights, const FeatureCurves& features,
                                            double max_turn_degrees) {
    // Far from the origin for its size, a mesh loses the bits the clipping
    // needs: work around its centre.
    Vec3 lo = mesh.positions[0], hi = mesh.positions[0];
    for (const Vec3& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Vec3 origin = 0.5 * (lo + hi);
    std::vector<Vec3> positions(mesh.positions.size()), sites(points.size());
    for (size_t v = 0; v < positions.size(); ++v) positions[v] = mesh.positions[v] - origin;
    for (size_t i = 0; i < sites.size(); ++i) sites[i] = points[i] - origin;

    const std::vector<std::vector<int>> under = triangles_under_points(mesh, points);
    const std::vector<int> patch = feature_patches(mesh, features);
    const FacingClipper clipper(mesh, positions, sites, weights, under, patch, std::cos(max_turn_degrees * M_PI / 180));
    std::vector<TrianglePieces> per_triangle(mesh.triangle_count());
    tbb::parallel_for(0, mesh.triangle_count(), [&](int t) { per_triangle[t] = clipper.clip(t); });

    RestrictedPowerDiagram diagram;
    for (const TrianglePieces& tp : per_triangle) {
        const int offset = static_cast<int>(diagram.piece_points.size());
        for (CellPiece piece : tp.pieces) {
            piece.first_vertex += offset;
            diagram.pieces.push_back(piece);
        }
        for (const Vec3& p : tp.points) diagram.piece_points.push_back(p + origin);
        diagram.piece_edge_labels.insert(diagram.piece_edge_labels.end(), tp.labels.begin(), tp.labels.end());
    }
    return diagram;
}

}  // namespace ccbn
