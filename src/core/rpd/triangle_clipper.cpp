#include "rpd/triangle_clipper.h"

#include <algorithm>
#include <cmath>

#include "rpd/owner_envelope.h"
#include "rpd/polygon_integrals.h"

namespace ccbn {

void TriangleClipper::clip_run(const int* triangles, int count, TriangleBatch& out) {
    for (int first = 0; first < count; first += kBlockTriangles) {
        const int size = std::min(kBlockTriangles, count - first);
        if (ctx_.power_tree) gather_block_candidates(triangles + first, size);
        for (int k = 0; k < size; ++k) clip(triangles[first + k], k, out);
    }
}

bool TriangleClipper::single_owner(int t) const {
    const Triangle& tri = ctx_.mesh.triangles[t];
    const int o0 = ctx_.vertex_owner[tri[0]];
    return o0 == ctx_.vertex_owner[tri[1]] && o0 == ctx_.vertex_owner[tri[2]];
}

void TriangleClipper::clip(int t, int slot, TriangleBatch& out) {
    const Triangle& tri = ctx_.mesh.triangles[t];
    if (single_owner(t)) {
        // Power cells are convex in space: a triangle whose corners one site
        // owns lies entirely in that site's cell (no bisector edge, so no normal).
        front_->assign_triangle(ctx_.mesh, ctx_.positions, t);
        record_piece(t, ctx_.vertex_owner[tri[0]], Vec3::Zero(), *front_, out);
        return;
    }
    const Vec3 normal = triangle_normal(ctx_.mesh, t);
    if (ctx_.power_tree) select_triangle_candidates(block_bounds_[slot], normal);
    visited_.clear();
    for (int k = 0; k < 3; ++k) {
        int seed = ctx_.vertex_owner[tri[k]];
        if (visited(seed)) continue;
        visited_.push_back(seed);
        queue_.assign(1, {seed, {-1, -1, -1}});
        while (!queue_.empty()) {
            const Discovered cell = queue_.back();
            queue_.pop_back();
            clip_cell(t, cell, normal, out);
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
// the envelope lies below the corner owners' own (owner_envelope.h). So every
// site that owns a piece has its lower bound over the triangle's box at most
// that envelope's maximum.
TriangleClipper::TriangleBound TriangleClipper::triangle_bound(int t) const {
    const Triangle& tri = ctx_.mesh.triangles[t];
    TriangleBound b;
    b.lo = b.hi = ctx_.positions[tri[0]];
    for (int k = 1; k < 3; ++k)
        b.lo = b.lo.cwiseMin(ctx_.positions[tri[k]]), b.hi = b.hi.cwiseMax(ctx_.positions[tri[k]]);
    Vec3 corners[3], owner_x[3];
    double owner_w[3];
    for (int k = 0; k < 3; ++k) {
        const int o = ctx_.vertex_owner[tri[k]];
        corners[k] = ctx_.positions[tri[k]], owner_x[k] = ctx_.sites[o], owner_w[k] = ctx_.weights[o];
    }
    b.envelope = owner_envelope_maximum(corners, owner_x, owner_w);
    return b;
}

// One search for the block's box and largest envelope finds every leaf
// that any of its triangles' own search would: a node's lower bound over the
// block's box is at most its bound over each triangle's box, in floating
// point too (the box's sides are the triangles' own coordinates). At a
// million sites, a search per triangle was a fifth of a diagram's work.
void TriangleClipper::gather_block_candidates(const int* triangles, int count) {
    block_leaves_.clear();
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    double envelope = -INFINITY;
    bool any = false;
    for (int k = 0; k < count; ++k) {
        if (single_owner(triangles[k])) continue;
        const TriangleBound& b = block_bounds_[k] = triangle_bound(triangles[k]);
        lo = lo.cwiseMin(b.lo), hi = hi.cwiseMax(b.hi);
        envelope = std::max(envelope, b.envelope);
        any = true;
    }
    if (any) ctx_.power_tree->collect_leaves(lo, hi, envelope, block_leaves_, stack_);
}

// The same tests and the same numbers as a search of the tree for this
// triangle alone, so the same candidates in the same order.
void TriangleClipper::select_triangle_candidates(const TriangleBound& b, const Vec3& normal) {
    candidates_.clear();
    ctx_.power_tree->collect_from_leaves(block_leaves_, b.lo, b.hi, b.envelope, candidates_);
    use_grid_ = static_cast<int>(candidates_.size()) >= kGridCandidates &&
                candidate_grid_.build(candidates_, ctx_.sites, ctx_.weights, normal, kGridWeightSpread);
    if (use_grid_) return;
    std::sort(candidates_.begin(), candidates_.end());  // by lower bound, ties by index
    columns_.gather(candidates_, ctx_.sites, ctx_.weights);
}

void TriangleClipper::CandidateColumns::gather(const std::vector<std::pair<double, int>>& sorted,
                                               const std::vector<Vec3>& sites, const std::vector<double>& weights) {
    const size_t n = sorted.size();
    for (auto* column : {&x, &y, &z, &w}) column->resize(n);
    for (size_t k = 0; k < n; ++k) {
        const int j = sorted[k].second;
        x[k] = sites[j].x(), y[k] = sites[j].y(), z[k] = sites[j].z(), w[k] = weights[j];
    }
}

inline double TriangleClipper::radius_squared(const Vec3& xs) const {
    double r = 0;  // pow_s is convex, so its maximum is at a vertex
    for (int k = 0; k < front_->count; ++k) r = std::max(r, (front_->points[k] - xs).squaredNorm());
    return r;
}

namespace {

/// The ball test (clip_by_triangle_candidates): a >= 2 R |e| means j cuts
/// nothing. The margin keeps the test on the safe side of rounding.
inline bool beyond_ball(double a, double e_squared, double radius_squared) {
    return (a > 0) & (a * a > 4 * radius_squared * e_squared * (1 + 1e-9));
}

}  // namespace

inline bool TriangleClipper::clip_unless_far(int s, int j, double& radius_squared) {
    const Vec3& xs = ctx_.sites[s];
    const double ws = ctx_.weights[s];
    const Vec3 e = ctx_.sites[j] - xs;
    const double e_squared = e.squaredNorm();
    const double a = e_squared + ws - ctx_.weights[j];
    if (beyond_ball(a, e_squared, radius_squared)) return true;
    if (!clip_by_bisector(*front_, xs, ws, ctx_.sites[j], ctx_.weights[j], j, *back_)) return true;
    std::swap(front_, back_);
    if (front_->empty()) return false;
    radius_squared = this->radius_squared(xs);
    return true;
}

// The candidates in order of their lower bound, or near s first where they
// are bucketed (clip_by_nearby_candidates), and these tests rule candidates
// j out before a clip, all exact:
//  - the lower bound: its lower bound over the triangle is not below the
//    piece's largest power of s (in sorted order, nor is any later one's);
//  - the ball test: with e = x_j - x_s and R the piece's largest distance
//    from x_s, pow_j - pow_s = |e|^2 + w_s - w_j - 2 (x - x_s).e >= a - 2 R |e|
//    on the piece, a = |e|^2 + w_s - w_j; so a >= 2 R |e| means j cuts
//    nothing. It costs a tenth of a clip and rejects most candidates
//    when many sites share a triangle (75K sites on the elephant's 5.6K
//    triangles: 60 of 77 clips per piece cut nothing).
void TriangleClipper::clip_by_triangle_candidates(int s, const int* hints) {
    const double ws = ctx_.weights[s];
    double r2 = radius_squared(ctx_.sites[s]);
    // Clipped first by its likely neighbours, the piece is near its final
    // shape at once: its smaller R stops the sorted scan sooner and lets the
    // ball test turn more candidates away. Where many sites share a triangle,
    // the candidates' order, one for all its sites, cut the piece down slowly
    // (bunny00, 1M sites: 22 cuts per piece).
    for (int h = 0; h < 3; ++h)
        if (hints[h] >= 0 && hints[h] != s && !clip_unless_far(s, hints[h], r2)) return;
    if (use_grid_) return clip_by_nearby_candidates(s, hints, r2);
    // Half the candidates pass the ball test, at random: as a branch it was
    // mispredicted half the time. So it runs over a block at once into a
    // mask, with the R of the block's start; the candidates it passes are
    // then taken in order as before (a cut only shrinks R, so those it
    // turns away stay away, and clip_unless_far tests the rest again).
    const Vec3& xs = ctx_.sites[s];
    const CandidateColumns& c = columns_;
    const int count = static_cast<int>(candidates_.size());
    for (int first = 0; first < count; first += kBallTestBlock) {
        const int size = std::min(kBallTestBlock, count - first);
        unsigned near = 0;
        for (int k = 0; k < size; ++k) {
            const int i = first + k;
            const double ex = c.x[i] - xs.x(), ey = c.y[i] - xs.y(), ez = c.z[i] - xs.z();
            const double e_squared = ex * ex + ey * ey + ez * ez;
            const double a = e_squared + ws - c.w[i];
            near |= static_cast<unsigned>(!beyond_ball(a, e_squared, r2)) << k;
        }
        // Sorted: once a candidate's bound reaches the piece's largest power
        // of s, no later one can beat s on the piece. The bound is checked
        // at the candidates the mask passes and at the block's end, which
        // stops where the scan of each one did, and makes the same clips.
        for (; near != 0; near &= near - 1) {
            const auto& [lower, j] = candidates_[first + __builtin_ctz(near)];
            if (lower >= r2 - ws) return;
            if (j != s && j != hints[0] && j != hints[1] && j != hints[2] && !clip_unless_far(s, j, r2)) return;
        }
        if (candidates_[first + size - 1].first >= r2 - ws) return;
    }
}

// The reach: with R the piece's largest distance from x_s, j can cut it only
// if |x_j - x_s| < R + sqrt(R^2 + w_j - w_s) (the ball test, solved for |e|),
// which rules out whole buckets at once (candidate_grid.h).
void TriangleClipper::clip_by_nearby_candidates(int s, const int* hints, double r2) {
    const Vec3& xs = ctx_.sites[s];
    const double ws = ctx_.weights[s];
    // Sites of weight at most w can cut only within R + S, S^2 = R^2 + w - w_s
    // (none if S^2 < 0); d >= R + S is q = d^2 - R^2 - S^2 >= 2 R S, squared
    // here to spare two square roots a bucket. The margins only widen the reach.
    auto out_of_reach = [&](double d2, double w, double lower) {
        if (lower >= r2 - ws) return true;  // as the sorted stop: none can beat s on the piece
        const double r2_wide = r2 * (1 + 1e-9);
        const double s2 = r2_wide + (w - ws) + 1e-9 * std::abs(w - ws);
        if (s2 < 0) return true;
        const double q = d2 * (1 - 1e-9) - r2_wide - s2;
        return q > 0 && q * q > 4 * r2_wide * s2;
    };
    candidate_grid_.visit_near(xs, out_of_reach, [&](double lower, int j) {
        if (lower >= r2 - ws || j == s || j == hints[0] || j == hints[1] || j == hints[2]) return true;
        return clip_unless_far(s, j, r2);
    });
}

void TriangleClipper::clip_cell(int t, const Discovered& cell, const Vec3& normal, TriangleBatch& out) {
    const int s = cell.site;
    front_->assign_triangle(ctx_.mesh, ctx_.positions, t);
    const SiteNeighbourhoods& hoods = ctx_.neighbourhoods;
    if (ctx_.power_tree) {
        clip_by_triangle_candidates(s, cell.hints);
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
    const int edges = front_->size();
    for (int k = 0; k < edges; ++k) {
        int j = front_->edge_label[k];
        if (j >= 0 && !visited(j)) {
            visited_.push_back(j);
            queue_.push_back({j, {s, front_->edge_label[k == 0 ? edges - 1 : k - 1], front_->edge_label[k + 1 == edges ? 0 : k + 1]}});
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
