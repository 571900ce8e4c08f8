#pragma once
// Power distance as a Euclidean distance in 4D. With W = max_i w_i, lift site
// i to (x_i, sqrt(W - w_i)) and a point x of space to (x, 0): then
//   |lift(x) - lift_i|^2 = |x - x_i|^2 - w_i + W = pow(x, i) + W,
// so the power-nearest site is the nearest lifted point, and a kd-tree over
// the lifted sites answers power queries, with bounds usable as certificates.
//
// The lift heights, and with them the neighbourhoods a certificate needs,
// grow with the spread of the weights. A weight field that grows linearly in
// space is free to remove: the sites (x_i + t, w_i + 2 t.x_i) have the same
// power diagram as (x_i, w_i) (the change is -2 t.x + |t|^2 for every site),
// so the lift uses the t that flattens the weights best (least squares).
#include <memory>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

using Vec4 = Eigen::Vector4d;

class LiftedSites {
public:
    LiftedSites(const std::vector<Vec3>& sites, const std::vector<double>& weights);
    ~LiftedSites();
    LiftedSites(const LiftedSites&) = delete;
    LiftedSites& operator=(const LiftedSites&) = delete;

    int size() const { return static_cast<int>(lifted_.size()); }
    const Vec4& lifted(int i) const { return lifted_[i]; }
    static Vec4 lift_point(const Vec3& x) { return Vec4(x.x(), x.y(), x.z(), 0.0); }
    /// |lift(x) - lift_i|^2 = pow(x, i) + (a term that depends on x only).
    double lifted_squared_distance(const Vec3& x, int i) const { return (lift_point(x) - lifted_[i]).squaredNorm(); }

    /// Index of the power-nearest site to x (the smallest index among ties
    /// is not guaranteed, but the answer is deterministic).
    int nearest(const Vec3& x) const;

    /// The k nearest lifted sites to q, nearest first, into `indices` and
    /// their squared 4D distances into `squared_distances`; returns the count.
    int nearest_k(const Vec4& q, int k, std::vector<int>& indices, std::vector<double>& squared_distances) const;

    /// The sites in the kd-tree's leaf order: queries issued in this order
    /// walk the tree coherently (far fewer cache misses than input order).
    const std::vector<int>& spatial_order() const { return spatial_order_; }

private:
    struct Tree;
    std::vector<int> spatial_order_;
    std::vector<Vec4> lifted_;
    std::unique_ptr<Tree> tree_;
};

}  // namespace ccbn
