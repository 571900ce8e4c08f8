#include "rpd/candidate_grid.h"

#include <algorithm>
#include <cmath>

namespace ccbn {
namespace {

/// About this many candidates a bucket: fewer makes more empty buckets to
/// step over, more makes more sites tested beyond a piece's reach.
constexpr double kSitesPerBucket = 2;
constexpr int kMaxBucketsPerSide = 16;


}  // namespace

int CandidateGrid::index_u(double u) const {
    return std::clamp(static_cast<int>((u - lo_u_) * inverse_u_), 0, size_u_ - 1);
}

int CandidateGrid::index_v(double v) const {
    return std::clamp(static_cast<int>((v - lo_v_) * inverse_v_), 0, size_v_ - 1);
}

bool CandidateGrid::build(const std::vector<std::pair<double, int>>& candidates, const std::vector<Vec3>& sites,
                          const std::vector<double>& weights, const Vec3& normal, double max_weight_spread) {
    // The plane of the two axes along which the triangle is widest.
    int drop = 0;
    for (int axis = 1; axis < 3; ++axis)
        if (std::abs(normal[axis]) > std::abs(normal[drop])) drop = axis;
    axis_u_ = drop == 0 ? 1 : 0;
    axis_v_ = drop == 2 ? 1 : 2;

    const int count = static_cast<int>(candidates.size());
    double hi_u = -INFINITY, hi_v = -INFINITY;
    lo_u_ = lo_v_ = INFINITY;
    max_weight_ = -INFINITY;
    min_lower_ = INFINITY;
    double min_weight = INFINITY;
    for (const auto& [lower, j] : candidates) {
        min_lower_ = std::min(min_lower_, lower);
        const Vec3& x = sites[j];
        lo_u_ = std::min(lo_u_, x[axis_u_]), hi_u = std::max(hi_u, x[axis_u_]);
        lo_v_ = std::min(lo_v_, x[axis_v_]), hi_v = std::max(hi_v, x[axis_v_]);
        max_weight_ = std::max(max_weight_, weights[j]);
        min_weight = std::min(min_weight, weights[j]);
    }
    // Square buckets, as far as the counts allow.
    const double extent_u = hi_u - lo_u_, extent_v = hi_v - lo_v_;
    const double buckets = count / kSitesPerBucket;
    const double aspect = extent_v > 0 ? extent_u / extent_v : kMaxBucketsPerSide;
    size_u_ = std::clamp(static_cast<int>(std::lround(std::sqrt(buckets * aspect))), 1, kMaxBucketsPerSide);
    size_v_ = std::clamp(static_cast<int>(std::lround(buckets / size_u_)), 1, kMaxBucketsPerSide);
    inverse_u_ = extent_u > 0 ? size_u_ / extent_u : 0;
    inverse_v_ = extent_v > 0 ? size_v_ / extent_v : 0;
    min_side_ = std::min(extent_u / size_u_, extent_v / size_v_);
    if (max_weight_ - min_weight > max_weight_spread * (extent_u / size_u_) * (extent_v / size_v_)) return false;

    // A counting sort by bucket: stable, so the order within a bucket is the
    // candidates' own, and the result does not depend on the thread count.
    buckets_.assign(size_u_ * size_v_, Bucket{});
    bucket_index_.resize(count);
    for (int k = 0; k < count; ++k) {
        const Vec3& x = sites[candidates[k].second];
        bucket_index_[k] = index_u(x[axis_u_]) * size_v_ + index_v(x[axis_v_]);
        ++buckets_[bucket_index_[k]].end;
    }
    int begin = 0;
    for (Bucket& b : buckets_) {
        const int size = b.end;
        b.begin = b.end = begin;
        begin += size;
        b.lo_u = b.lo_v = INFINITY;
        b.hi_u = b.hi_v = b.max_weight = -INFINITY;
        b.min_lower = INFINITY;
    }
    sites_.resize(count);
    for (int k = 0; k < count; ++k) {
        const Vec3& x = sites[candidates[k].second];
        Bucket& b = buckets_[bucket_index_[k]];
        sites_[b.end++] = candidates[k];
        b.max_weight = std::max(b.max_weight, weights[candidates[k].second]);
        b.min_lower = std::min(b.min_lower, candidates[k].first);
        // The box of the sites themselves, not of the bucket's cell: exact,
        // whatever the rounding of the cell's sides.
        b.lo_u = std::min(b.lo_u, x[axis_u_]), b.hi_u = std::max(b.hi_u, x[axis_u_]);
        b.lo_v = std::min(b.lo_v, x[axis_v_]), b.hi_v = std::max(b.hi_v, x[axis_v_]);
    }
    return true;
}

}  // namespace ccbn
