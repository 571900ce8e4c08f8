#pragma once
// A 3D kd-tree over the weighted sites whose nodes also keep their largest
// weight: for any box B and node with box N and largest weight w_max,
//   |B - N|^2 - w_max <= pow_j(x)   for every site j of the node and x in B,
// so whole nodes can be ruled out of a power query. Used for the power-nearest
// site of the mesh vertices and for the candidate sites of groups of mesh
// triangles (triangle_clipper.h); exact for any spread of the weights.
#include <algorithm>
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

    /// Smaller leaves prune the clipping's candidate searches finer: 8
    /// against 16 took 1.5% fewer instructions for a diagram of 250K random
    /// sites on a 300K-face bunny (callgrind, one thread); 4 took 1.5% more.
    static constexpr int kLeafSize = 8;

    /// Lower bound of pow_j over a box, for every j in node k.
    double node_bound(int k, const Vec3& box_lo, const Vec3& box_hi) const;

    /// The power-nearest site to x: min (pow_j(x), j), so ties go to the
    /// smallest index. A guess (a site likely near, or -1) only speeds the
    /// search up; `stack` is scratch space.
    int nearest(const Vec3& x, int guess, std::vector<std::pair<double, int>>& stack) const;

    /// Every leaf whose node_bound over the box is at most `bound`, appended
    /// to `leaves`: they hold every site j whose lower bound of pow_j over
    /// the box, |box - x_j|^2 - w_j, is at most `bound`.
    void collect_leaves(const Vec3& box_lo, const Vec3& box_hi, double bound, std::vector<int>& leaves,
                        std::vector<int>& stack) const;

    /// Every site j of the given leaves whose lower bound of pow_j over the
    /// box is at most `bound`, as (lower bound, j) pairs appended to `out`.
    /// Leaves found for a larger box (and bound) give all of them.
    void collect_from_leaves(const std::vector<int>& leaves, const Vec3& box_lo, const Vec3& box_hi, double bound,
                             std::vector<std::pair<double, int>>& out) const;

private:
    void build(int index, int begin, int end);

    /// The sites in tree order, so that a leaf's are read in one sweep
    /// rather than looked up one by one through order_ (the searches from
    /// a million mesh triangles spent a quarter of a diagram's clipping in
    /// the tree).
    struct PackedSite {
        Vec3 x;
        double w;
    };
    void pack_sites();

    const std::vector<Vec3>& sites_;
    const std::vector<double>& weights_;
    std::vector<int> order_;
    std::vector<Node> nodes_;
    std::vector<PackedSite> packed_;  ///< packed_[k]: site order_[k]
};

/// Squared distance between two axis-aligned boxes (0 if they overlap).
/// Inline: the clipping's candidate filters call it tens of millions of
/// times per diagram at a million sites.
inline double box_distance_squared(const Vec3& a_lo, const Vec3& a_hi, const Vec3& b_lo, const Vec3& b_hi) {
    double d = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const double gap = std::max(std::max(b_lo[axis] - a_hi[axis], a_lo[axis] - b_hi[axis]), 0.0);
        d += gap * gap;
    }
    return d;
}

inline double PowerTree::node_bound(int k, const Vec3& box_lo, const Vec3& box_hi) const {
    const Node& n = nodes_[k];
    return box_distance_squared(box_lo, box_hi, n.lo, n.hi) - n.max_weight;
}

}  // namespace ccbn
