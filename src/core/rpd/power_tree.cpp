#include "rpd/power_tree.h"

#include <algorithm>
#include <numeric>

namespace ccbn {

double box_distance_squared(const Vec3& a_lo, const Vec3& a_hi, const Vec3& b_lo, const Vec3& b_hi) {
    double d = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const double gap = std::max({0.0, b_lo[axis] - a_hi[axis], a_lo[axis] - b_hi[axis]});
        d += gap * gap;
    }
    return d;
}

PowerTree::PowerTree(const std::vector<Vec3>& sites, const std::vector<double>& weights)
    : sites_(sites), weights_(weights), order_(sites.size()) {
    std::iota(order_.begin(), order_.end(), 0);
    nodes_.reserve(2 * sites.size() / kLeafSize + 2);
    if (!sites.empty()) build(0, static_cast<int>(sites.size()));
}

int PowerTree::build(int begin, int end) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back(Node{Vec3::Zero(), Vec3::Zero(), 0, 0, 0});
    Node node;
    node.begin = begin;
    node.end = end;
    node.lo = node.hi = sites_[order_[begin]];
    node.max_weight = weights_[order_[begin]];
    for (int k = begin; k < end; ++k) {
        node.lo = node.lo.cwiseMin(sites_[order_[k]]);
        node.hi = node.hi.cwiseMax(sites_[order_[k]]);
        node.max_weight = std::max(node.max_weight, weights_[order_[k]]);
    }
    if (end - begin > kLeafSize) {
        int axis = 0;
        (node.hi - node.lo).maxCoeff(&axis);
        const int middle = begin + (end - begin) / 2;
        // Ties broken by index: the same tree, and so the same bits, every time.
        std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end, [&](int a, int b) {
            return sites_[a][axis] != sites_[b][axis] ? sites_[a][axis] < sites_[b][axis] : a < b;
        });
        node.left = build(begin, middle);
        node.right = build(middle, end);
    }
    nodes_[index] = node;
    return index;
}

double PowerTree::node_bound(int k, const Vec3& box_lo, const Vec3& box_hi) const {
    const Node& n = nodes_[k];
    return box_distance_squared(box_lo, box_hi, n.lo, n.hi) - n.max_weight;
}

}  // namespace ccbn
