#include "rpd/triangle_clipper.h"

#include <algorithm>
#include <cmath>

#include "rpd/polygon_integrals.h"

namespace ccbn {

void TriangleClipper::clip_run(const int* triangles, int count, TriangleBatch& out) {
    for (int first = 0; first < count; first += kTrianglesPerSearch) {
        const int group = std::min(kTrianglesPerSearch, count - first);
        if (ctx_.power_tree) gather_group_candidates(triangles + first, group);
        for (int k = 0; k < group; ++k) clip(triangles[first + k], k, out);
    }
}

bool TriangleClipper::single_owner(int t) const {
    const Triangle& tri = ctx_.mesh.triangles[t];
    const int o0 = ctx_.vertex_owner[tri[0]];
    return o0 == ctx_.vertex_owner[tri[1]] && o0 == ctx_.vertex_owner[tri[2]];
}

void TriangleClipper::clip(int t, int in_group, TriangleBatch& out) {
    const Triangle& tri = ctx_.mesh.triangles[t];
    if (single_owner(t)) {
        // Power cells are convex in space: a triangle whose corners one site
        // owns lies entirely in that site's cell (no bisector edge, so no normal).
        front_->assign_triangle(ctx_.mesh, ctx_.positions, t);
        record_piece(t, ctx_.vertex_owner[tri[0]], Vec3::Zero(), *front_, out);
        return;
    }
    const Vec3 normal = triangle_normal(ctx_.mesh, t);
    if (ctx_.power_tree) gather_triangle_candidates(group_bounds_[in_group]);
    visited_.clear();
    for (int k = 0; k < 3; ++k) {
        int seed = ctx_.vertex_owner[tri[k]];
        if (visited(seed)) continue;
        visited_.push_back(seed);
        queue_.assign(1, seed);
        while (!queue_.empty()) {
            int s = queue_.back();
            queue_.pop_back();
            clip_cell(t, s, normal, out);
        }
    }
}

bool TriangleClipper::visited(int s) const { return std::find(visited_.begin(), visited_.end(), s) != visited_.end(); }

double TriangleClipper::max_lifted_squared(int s) const {
    double reach = 0;
    for (int k = 0; k < front_->count; ++k)
        reach = std::max(reach, ctx_.lifted->lifted_squared_distance(front_->points[k], s));
    return reach;
}

bool TriangleClipper::clip_by_neighbours(int s, const int* order, int count, double radius) {
    const Vec3& xs = ctx_.sites[s];
    const double ws = ctx_.weights[s];
    if (ctx_.neighbourhoods.exact) {  // the power neighbours themselves: clip by all
        for (int r = 0; r < count; ++r)
            if (clip_by_bisector(*front_, xs, ws, ctx_.sites[order[r]], ctx_.weights[order[r]], order[r], *back_)) {
                std::swap(front_, back_);
                if (front_->empty()) return true;
            }
        return true;
    }
    const Vec4& ls = ctx_.lifted->lifted(s);
    double reach = max_lifted_squared(s);
    for (int r = 0; r < count; ++r) {
        int j = order[r];
        if ((ctx_.lifted->lifted(j) - ls).squaredNorm() >= 4 * reach) return true;
        if (clip_by_bisector(*front_, xs, ws, ctx_.sites[j], ctx_.weights[j], j, *back_)) {
            std::swap(front_, back_);
            if (front_->empty()) return true;
            reach = max_lifted_squared(s);
        }
    }
    return radius * radius >= 4 * reach;  // everything left out is beyond the radius
}

// No site can own a point of a triangle above the lower envelope there, and
// the envelope lies below pow_o for each corner owner o, whose maximum over
// the triangle is at a corner (pow_o is convex). So every site that owns a
// piece has its lower bound over the triangle's box at most
// U = min_o max_corner pow_o.
TriangleClipper::TriangleBound TriangleClipper::triangle_bound(int t) const {
    const Triangle& tri = ctx_.mesh.triangles[t];
    TriangleBound b;
    b.lo = b.hi = ctx_.positions[tri[0]];
    for (int k = 1; k < 3; ++k)
        b.lo = b.lo.cwiseMin(ctx_.positions[tri[k]]), b.hi = b.hi.cwiseMax(ctx_.positions[tri[k]]);
    b.envelope = INFINITY;
    for (int k = 0; k < 3; ++k) {
        const int o = ctx_.vertex_owner[tri[k]];
        double top = -INFINITY;
        for (int c = 0; c < 3; ++c)
            top = std::max(top, (ctx_.positions[tri[c]] - ctx_.sites[o]).squaredNorm() - ctx_.weights[o]);
        b.envelope = std::min(b.envelope, top);
    }
    return b;
}

// One tree search serves a group of triangles close along the curve: their
// union box and largest bound give a superset of each one's candidates,
// which a scan then filters. The filtered list is each triangle's own exact
// set, whatever group it fell in, so the result does not depend on grouping.
void TriangleClipper::gather_group_candidates(const int* triangles, int count) {
    TriangleBound group{Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY), -INFINITY};
    bool any = false;
    for (int k = 0; k < count; ++k) {
        if (single_owner(triangles[k])) continue;  // clipped without candidates
        const TriangleBound& b = group_bounds_[k] = triangle_bound(triangles[k]);
        group.lo = group.lo.cwiseMin(b.lo), group.hi = group.hi.cwiseMax(b.hi);
        group.envelope = std::max(group.envelope, b.envelope);
        any = true;
    }
    group_candidates_.clear();
    if (any) ctx_.power_tree->collect(group.lo, group.hi, group.envelope, group_candidates_, stack_);
}

void TriangleClipper::gather_triangle_candidates(const TriangleBound& b) {
    candidates_.clear();
    for (const auto& [group_lower, j] : group_candidates_) {
        const double lower = ctx_.power_tree->site_bound(j, b.lo, b.hi);
        if (lower <= b.envelope) candidates_.emplace_back(lower, j);
    }
    std::sort(candidates_.begin(), candidates_.end());  // by lower bound, ties by index
}

void TriangleClipper::clip_by_triangle_candidates(int s) {
    const Vec3& xs = ctx_.sites[s];
    const double ws = ctx_.weights[s];
    auto reach = [&] {  // max over the piece of pow_s (convex: at a vertex)
        double top = -INFINITY;
        for (int k = 0; k < front_->count; ++k) top = std::max(top, (front_->points[k] - xs).squaredNorm() - ws);
        return top;
    };
    double top = reach();
    for (const auto& [lower, j] : candidates_) {
        if (lower >= top) return;  // sorted: no later candidate can beat s on the piece
        if (j == s || !clip_by_bisector(*front_, xs, ws, ctx_.sites[j], ctx_.weights[j], j, *back_)) continue;
        std::swap(front_, back_);
        if (front_->empty()) return;
        top = reach();
    }
}

void TriangleClipper::clip_cell(int t, int s, const Vec3& normal, TriangleBatch& out) {
    front_->assign_triangle(ctx_.mesh, ctx_.positions, t);
    const SiteNeighbourhoods& hoods = ctx_.neighbourhoods;
    if (ctx_.power_tree) {
        clip_by_triangle_candidates(s);
    } else if (!clip_by_neighbours(s, hoods.begin(s), hoods.count(s), hoods.radius[s])) {
        // Rare: the stored neighbourhood is too small for this piece. Widen
        // the search around s and clip again (clipping twice is harmless).
        ++out.fallbacks;
        for (int k = 4 * hoods.count(s) + 4;; k *= 2) {
            int found = ctx_.lifted->nearest_k(ctx_.lifted->lifted(s), k + 1, wide_, wide_squared_);
            double radius = found == ctx_.lifted->size() ? INFINITY : std::sqrt(wide_squared_.back());
            wide_.erase(std::remove(wide_.begin(), wide_.end(), s), wide_.end());
            if (clip_by_neighbours(s, wide_.data(), static_cast<int>(wide_.size()), radius)) break;
        }
    }
    if (front_->empty()) return;
    record_piece(t, s, normal, *front_, out);
    for (int k = 0; k < front_->size(); ++k) {
        int j = front_->edge_label[k];
        if (j >= 0 && !visited(j)) {
            visited_.push_back(j);
            queue_.push_back(j);
        }
    }
}

void TriangleClipper::record_piece(int t, int s, const Vec3& normal, const ClipPolygon& cell, TriangleBatch& out) {
    const Vec3& xs = ctx_.sites[s];
    PolygonIntegrals integrals = integrate_polygon(cell, xs);
    PieceRecord piece{s, integrals.mass, integrals.first_moment, integrals.second_moment, -1, 0};
    if (ctx_.keep_geometry) {
        piece.first_point = static_cast<int>(out.points.size());
        piece.point_count = cell.size();
        out.points.insert(out.points.end(), cell.points.begin(), cell.points.begin() + cell.count);
        out.labels.insert(out.labels.end(), cell.edge_label.begin(), cell.edge_label.begin() + cell.count);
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
        out.hessian.push_back({s, j, 0.5 * edge_density_integral(cell, k) / in_plane,
                               0.5 * edge_density_moment(cell, k) / in_plane});
    }
}

}  // namespace ccbn
