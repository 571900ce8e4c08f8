#pragma once
// The candidate sites of one mesh triangle, bucketed on a small grid in the
// coordinate plane closest to the triangle's, so that each cell's piece is
// clipped by the candidates near its site first and stops once no bucket
// left is near enough to cut it.
//
// Why: where a triangle holds many sites, each of its pieces scanned the
// triangle's whole candidate list (bunny00 with 1M sites: 142 candidates a
// triangle, 76 tested per piece, of which about 12 lie near enough to cut).
//
// The stop is exact: dropping a coordinate never lengthens a distance, so a
// bucket whose 2D box lies at a distance d from the site holds only sites at
// least d away, of weights at most its largest; the clipper tells whether
// such sites can cut the piece.
#include <cmath>
#include <utility>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

class CandidateGrid {
public:
    /// Buckets the (lower bound, site) candidates of a triangle with normal n;
    /// false, and no grid, where their weights spread over more than
    /// max_weight_spread times a bucket's area.
    bool build(const std::vector<std::pair<double, int>>& candidates, const std::vector<Vec3>& sites,
               const std::vector<double>& weights, const Vec3& normal, double max_weight_spread = INFINITY);

    /// Calls visit(lower bound, site) for the candidates near x, those of x's
    /// own bucket first, until visit returns false. out_of_reach(d2, w, lower)
    /// says that no site at a squared distance of at least d2 from x, of
    /// weight at most w and of lower bound at least `lower` can matter; it
    /// is asked again after every visit, and its answers may only grow more
    /// permissive (the piece only shrinks).
    template <class OutOfReach, class Visit>
    void visit_near(const Vec3& x, OutOfReach&& out_of_reach, Visit&& visit) const;

private:
    struct Bucket {
        int begin = 0, end = 0;  ///< range in sites_
        double lo_u, hi_u, lo_v, hi_v;  ///< the box of its sites
        double max_weight;
        double min_lower;  ///< the smallest lower bound of its sites
    };
    int index_u(double u) const;
    int index_v(double v) const;
    /// The bucket's sites, unless its box lies out of reach; false once visit stops.
    template <class OutOfReach, class Visit>
    bool visit_bucket(const Bucket& b, double u, double v, OutOfReach& out_of_reach, Visit& visit) const;

    int axis_u_ = 0, axis_v_ = 1;
    int size_u_ = 1, size_v_ = 1;  ///< buckets along each axis
    double lo_u_ = 0, lo_v_ = 0, inverse_u_ = 0, inverse_v_ = 0;
    double min_side_ = 0;  ///< the shorter side of a bucket
    double max_weight_ = 0;  ///< over all candidates, for the rings left
    double min_lower_ = 0;
    std::vector<std::pair<double, int>> sites_;  ///< the (lower bound, site) candidates, grouped by bucket
    std::vector<Bucket> buckets_;       ///< bucket (iu, iv) at iu * size_v_ + iv
    std::vector<int> bucket_index_;     ///< scratch: each candidate's bucket
};

template <class OutOfReach, class Visit>
bool CandidateGrid::visit_bucket(const Bucket& b, double u, double v, OutOfReach& out_of_reach, Visit& visit) const {
    if (b.begin == b.end) return true;
    const double du = std::max(std::max(b.lo_u - u, u - b.hi_u), 0.0);
    const double dv = std::max(std::max(b.lo_v - v, v - b.hi_v), 0.0);
    if (out_of_reach(du * du + dv * dv, b.max_weight, b.min_lower)) return true;
    for (int k = b.begin; k < b.end; ++k)
        if (!visit(sites_[k].first, sites_[k].second)) return false;
    return true;
}

// In rings of buckets around x's own, nearest first: clipped by its nearest
// sites first, the piece shrinks to near its final size at once, and so does
// its reach. A bucket `ring` steps away holds only sites at least ring - 1
// bucket sides from x along u or v (the bucket index is monotone in the
// coordinate); the 1% margin is far above any rounding of the sides.
template <class OutOfReach, class Visit>
void CandidateGrid::visit_near(const Vec3& x, OutOfReach&& out_of_reach, Visit&& visit) const {
    const double u = x[axis_u_], v = x[axis_v_];
    const int cu = index_u(u), cv = index_v(v);
    const int rings = std::max(std::max(cu, size_u_ - 1 - cu), std::max(cv, size_v_ - 1 - cv));
    auto at = [&](int iu, int iv) {
        return iu < 0 || iv < 0 || iu >= size_u_ || iv >= size_v_
                   ? true
                   : visit_bucket(buckets_[iu * size_v_ + iv], u, v, out_of_reach, visit);
    };
    if (!at(cu, cv)) return;
    for (int ring = 1; ring <= rings; ++ring) {
        const double gap = (ring - 1) * min_side_ / 1.01;
        if (out_of_reach(gap * gap, max_weight_, min_lower_)) return;
        for (int iu = cu - ring; iu <= cu + ring; ++iu)
            if (!at(iu, cv - ring) || !at(iu, cv + ring)) return;
        for (int iv = cv - ring + 1; iv <= cv + ring - 1; ++iv)
            if (!at(cu - ring, iv) || !at(cu + ring, iv)) return;
    }
}

}  // namespace ccbn
