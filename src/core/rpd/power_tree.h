#pragma once
// A 3D kd-tree over the sites whose nodes also keep their largest weight, so
// that a whole node can be ruled out of a cell: no site j in a node with box B
// and largest weight w_max can beat site s anywhere in a polygon P when
//   min_{x in box(P)} |x - B|^2 - w_max >= max_{x in P} pow_s(x).
// Searching nearest-bound-first and stopping at the first such bound gives
// exact cells for any spread of the weights, without a regular triangulation.
#include <utility>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

class PowerTree {
public:
    struct Node {
        Vec3 lo, hi;         ///< bounding box of the node's sites
        double max_weight;
        int begin, end;      ///< range in order()
        int left = -1, right = -1;  ///< children, -1 for a leaf
    };

    PowerTree(const std::vector<Vec3>& sites, const std::vector<double>& weights);

    const std::vector<Node>& nodes() const { return nodes_; }
    const std::vector<int>& order() const { return order_; }  ///< site indices, node ranges contiguous
    static constexpr int kLeafSize = 16;

    /// Lower bound of pow_j over a box, for every j in node k.
    double node_bound(int k, const Vec3& box_lo, const Vec3& box_hi) const;

    /// The power-nearest site to x: min (pow_j(x), j), so ties go to the
    /// smallest index. A guess (a site likely near, or -1) only speeds the
    /// search up; `stack` is scratch space.
    int nearest(const Vec3& x, int guess, std::vector<std::pair<double, int>>& stack) const;

    /// Every site j whose lower bound of pow_j over the box, |box - x_j|^2 - w_j,
    /// is at most `bound`, as (lower bound, j) pairs appended to `out`.
    void collect(const Vec3& box_lo, const Vec3& box_hi, double bound, std::vector<std::pair<double, int>>& out,
                 std::vector<int>& stack) const;

private:
    void build(int index, int begin, int end);

    const std::vector<Vec3>& sites_;
    const std::vector<double>& weights_;
    std::vector<int> order_;
    std::vector<Node> nodes_;
};

/// Squared distance between two axis-aligned boxes (0 if they overlap).
double box_distance_squared(const Vec3& a_lo, const Vec3& a_hi, const Vec3& b_lo, const Vec3& b_hi);

}  // namespace ccbn
