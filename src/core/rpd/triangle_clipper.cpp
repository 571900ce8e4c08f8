#include "rpd/triangle_clipper.h"

#include <algorithm>
#include <cmath>

#include "rpd/polygon_integrals.h"

namespace ccbn {

void TriangleClipper::clip(int t, TriangleBatch& out) {
    const Triangle& tri = ctx_.mesh.triangles[t];
    const int o0 = ctx_.vertex_owner[tri[0]];
    const Vec3 normal = triangle_normal(ctx_.mesh, t);
    if (o0 == ctx_.vertex_owner[tri[1]] && o0 == ctx_.vertex_owner[tri[2]]) {
        // Power cells are convex in space: a triangle whose corners one site
        // owns lies entirely in that site's cell.
        front_.assign_triangle(ctx_.mesh, t);
        record_piece(t, o0, normal, front_, out);
        return;
    }
    collect_corner_neighbourhood(t);
    if (clip_with_candidates(t, ctx_.lifted.lifted(o0), ctx_.neighbourhoods.radius(o0), out)) return;

    ++out.fallbacks;
    for (int k = 2 * (ctx_.neighbourhoods.count(o0) + 3);; k *= 2) {
        Vec4 center;
        double radius;
        collect_nearest_to_centroid(t, k, center, radius);
        if (clip_with_candidates(t, center, radius, out)) return;
    }
}

void TriangleClipper::collect_corner_neighbourhood(int t) {
    const Triangle& tri = ctx_.mesh.triangles[t];
    const int o0 = ctx_.vertex_owner[tri[0]];
    candidates_.assign(1, o0);
    const int* hood = ctx_.neighbourhoods.begin(o0);
    candidates_.insert(candidates_.end(), hood, hood + ctx_.neighbourhoods.count(o0));
    for (int k = 1; k < 3; ++k) {
        int o = ctx_.vertex_owner[tri[k]];
        if (std::find(candidates_.begin(), candidates_.end(), o) == candidates_.end()) candidates_.push_back(o);
    }
}

void TriangleClipper::collect_nearest_to_centroid(int t, int k, Vec4& center, double& radius) {
    const SurfaceMesh& mesh = ctx_.mesh;
    Vec3 centroid = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
    center = LiftedSites::lift_point(centroid);
    int found = ctx_.lifted.nearest_k(center, k, candidates_, squared_);
    radius = found < ctx_.lifted.size() ? std::sqrt(squared_.back()) : std::numeric_limits<double>::infinity();
}

bool TriangleClipper::visited(int s) const { return std::find(visited_.begin(), visited_.end(), s) != visited_.end(); }

bool TriangleClipper::clip_with_candidates(int t, const Vec4& center, double radius, TriangleBatch& out) {
    const size_t pieces_before = out.pieces.size(), hessian_before = out.hessian.size(),
                 points_before = out.points.size();
    const Triangle& tri = ctx_.mesh.triangles[t];
    const Vec3 normal = triangle_normal(ctx_.mesh, t);
    max_piece_power_ = 0;
    covered_area_ = 0;
    visited_.clear();

    // Breadth-first over cells sharing bisector edges, from the corner owners:
    // the pieces of a convex triangle form a connected adjacency graph.
    for (int k = 0; k < 3; ++k) {
        int seed = ctx_.vertex_owner[tri[k]];
        if (visited(seed) || std::find(candidates_.begin(), candidates_.end(), seed) == candidates_.end()) continue;
        visited_.push_back(seed);
        queue_.assign(1, seed);
        while (!queue_.empty()) {
            int s = queue_.back();
            queue_.pop_back();
            clip_cell(t, s, normal, out);
        }
    }
    // A sliver lost to rounding in the walk: fall back to every candidate.
    double area = triangle_area(ctx_.mesh, t);
    if (std::abs(covered_area_ - area) > 1e-9 * area)
        for (int s : candidates_)
            if (!visited(s)) {
                visited_.push_back(s);
                clip_cell(t, s, normal, out);
            }

    double reach = 0;
    for (int k = 0; k < 3; ++k) reach = std::max(reach, (LiftedSites::lift_point(ctx_.mesh.corner(t, k)) - center).norm());
    if (std::isinf(radius) || radius - reach >= std::sqrt(max_piece_power_)) return true;

    out.pieces.resize(pieces_before);
    out.piece_triangle.resize(pieces_before);
    out.hessian.resize(hessian_before);
    out.points.resize(points_before);
    out.labels.resize(points_before);
    return false;
}

void TriangleClipper::clip_cell(int t, int s, const Vec3& normal, TriangleBatch& out) {
    front_.assign_triangle(ctx_.mesh, t);
    const Vec3& xs = ctx_.sites[s];
    const double ws = ctx_.weights[s];
    for (int j : candidates_) {
        if (j == s) continue;
        if (clip_by_bisector(front_, xs, ws, ctx_.sites[j], ctx_.weights[j], j, back_)) std::swap(front_, back_);
        if (front_.empty()) return;
    }
    record_piece(t, s, normal, front_, out);
    for (int k = 0; k < front_.size(); ++k) {
        int j = front_.edge_label[k];
        if (j >= 0 && !visited(j)) {
            visited_.push_back(j);
            queue_.push_back(j);
        }
    }
}

void TriangleClipper::record_piece(int t, int s, const Vec3& normal, const ClipPolygon& cell, TriangleBatch& out) {
    const Vec3& xs = ctx_.sites[s];
    PolygonIntegrals integrals = integrate_polygon(cell, xs);
    covered_area_ += integrals.area;
    const double lift = ctx_.lifted.max_weight() - ctx_.weights[s];
    for (const Vec3& p : cell.points) max_piece_power_ = std::max(max_piece_power_, (p - xs).squaredNorm() + lift);

    PieceRecord piece{s, integrals.mass, integrals.first_moment, integrals.second_moment, -1, 0};
    if (ctx_.keep_geometry) {
        piece.first_point = static_cast<int>(out.points.size());
        piece.point_count = cell.size();
        out.points.insert(out.points.end(), cell.points.begin(), cell.points.end());
        out.labels.insert(out.labels.end(), cell.edge_label.begin(), cell.edge_label.end());
    }
    out.pieces.push_back(piece);
    out.piece_triangle.push_back(t);

    for (int k = 0; k < cell.size(); ++k) {
        int j = cell.edge_label[k];
        if (j <= s) continue;  // each pair once, from its lower index (also skips triangle sides)
        int next = k + 1 == cell.size() ? 0 : k + 1;
        if ((cell.points[next] - cell.points[k]).norm() <= ctx_.min_edge_length) continue;
        Vec3 e = ctx_.sites[j] - xs;
        double in_plane = (e - e.dot(normal) * normal).norm();
        if (in_plane <= 0) continue;
        out.hessian.push_back({s, j, 0.5 * edge_density_integral(cell, k) / in_plane});
    }
}

}  // namespace ccbn
