#include "rpd/triangle_clipper.h"

#include <algorithm>
#include <cmath>

#include "rpd/polygon_integrals.h"

namespace ccbn {

void TriangleClipper::clip(int t, TriangleBatch& out) {
    const Triangle& tri = ctx_.mesh.triangles[t];
    const Vec3 normal = triangle_normal(ctx_.mesh, t);
    const int o0 = ctx_.vertex_owner[tri[0]];
    if (o0 == ctx_.vertex_owner[tri[1]] && o0 == ctx_.vertex_owner[tri[2]]) {
        // Power cells are convex in space: a triangle whose corners one site
        // owns lies entirely in that site's cell.
        front_->assign_triangle(ctx_.mesh, t);
        record_piece(t, o0, normal, *front_, out);
        return;
    }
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
        reach = std::max(reach, ctx_.lifted.lifted_squared_distance(front_->points[k], s));
    return reach;
}

bool TriangleClipper::clip_by_neighbours(int s, const int* order, int count, double radius) {
    const Vec3& xs = ctx_.sites[s];
    const double ws = ctx_.weights[s];
    const Vec4& ls = ctx_.lifted.lifted(s);
    const bool exact = ctx_.neighbourhoods.exact;
    double reach = exact ? 0.0 : max_lifted_squared(s);
    for (int r = 0; r < count; ++r) {
        int j = order[r];
        if (!exact && (ctx_.lifted.lifted(j) - ls).squaredNorm() >= 4 * reach) return true;
        if (clip_by_bisector(*front_, xs, ws, ctx_.sites[j], ctx_.weights[j], j, *back_)) {
            std::swap(front_, back_);
            if (front_->empty()) return true;
            if (!exact) reach = max_lifted_squared(s);
        }
    }
    return exact || radius * radius >= 4 * reach;  // everything left out is beyond the radius
}

void TriangleClipper::clip_by_power_tree(int s) {
    const Vec3& xs = ctx_.sites[s];
    const double ws = ctx_.weights[s];
    const PowerTree& tree = *ctx_.power_tree;
    Vec3 lo, hi;
    double reach = 0;  // max over the piece of pow_s (convex: at a vertex)
    auto measure = [&] {
        lo = hi = front_->points[0];
        reach = -INFINITY;
        for (int k = 0; k < front_->count; ++k) {
            lo = lo.cwiseMin(front_->points[k]);
            hi = hi.cwiseMax(front_->points[k]);
            reach = std::max(reach, (front_->points[k] - xs).squaredNorm() - ws);
        }
    };
    measure();
    const auto later = [](const std::pair<double, int>& a, const std::pair<double, int>& b) {
        return a.first != b.first ? a.first > b.first : a.second > b.second;  // min-heap, ties by item
    };
    auto push = [&](double bound, int item) {
        if (bound >= reach) return;
        heap_.emplace_back(bound, item);
        std::push_heap(heap_.begin(), heap_.end(), later);
    };
    heap_.clear();
    push(tree.node_bound(0, lo, hi), 0);
    while (!heap_.empty()) {
        std::pop_heap(heap_.begin(), heap_.end(), later);
        const auto [bound, item] = heap_.back();
        heap_.pop_back();
        if (bound >= reach) break;  // bounds only grow from here: nothing left can cut the piece
        if (item < 0) {
            const int j = -item - 1;
            if (j != s && clip_by_bisector(*front_, xs, ws, ctx_.sites[j], ctx_.weights[j], j, *back_)) {
                std::swap(front_, back_);
                if (front_->empty()) return;
                measure();
            }
            continue;
        }
        const PowerTree::Node& node = tree.nodes()[item];
        if (node.left >= 0) {
            push(tree.node_bound(node.left, lo, hi), node.left);
            push(tree.node_bound(node.right, lo, hi), node.right);
            continue;
        }
        for (int k = node.begin; k < node.end; ++k) {
            const int j = tree.order()[k];
            const Vec3& xj = ctx_.sites[j];
            push(box_distance_squared(lo, hi, xj, xj) - ctx_.weights[j], -(j + 1));
        }
    }
}

void TriangleClipper::clip_cell(int t, int s, const Vec3& normal, TriangleBatch& out) {
    front_->assign_triangle(ctx_.mesh, t);
    const SiteNeighbourhoods& hoods = ctx_.neighbourhoods;
    if (ctx_.power_tree) {
        clip_by_power_tree(s);
    } else if (!clip_by_neighbours(s, hoods.begin(s), hoods.count(s), hoods.radius[s])) {
        // Rare: the stored neighbourhood is too small for this piece. Widen
        // the search around s and clip again (clipping twice is harmless).
        ++out.fallbacks;
        for (int k = 4 * hoods.count(s) + 4;; k *= 2) {
            int found = ctx_.lifted.nearest_k(ctx_.lifted.lifted(s), k + 1, wide_, wide_squared_);
            double radius = found == ctx_.lifted.size() ? INFINITY : std::sqrt(wide_squared_.back());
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
