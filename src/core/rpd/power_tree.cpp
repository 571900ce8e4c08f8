#include "rpd/power_tree.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tbb/parallel_invoke.h>

namespace ccbn {

namespace {

/// Nodes of the subtree over `count` sites: its shape depends on the count only.
int subtree_nodes(int count) {
    return count > PowerTree::kLeafSize ? 1 + subtree_nodes(count / 2) + subtree_nodes(count - count / 2) : 1;
}

}  // namespace

PowerTree::PowerTree(const std::vector<Vec3>& sites, const std::vector<double>& weights)
    : sites_(sites), weights_(weights), order_(sites.size()) {
    std::iota(order_.begin(), order_.end(), 0);
    if (sites.empty()) return;
    nodes_.resize(subtree_nodes(static_cast<int>(sites.size())));
    build(0, 0, static_cast<int>(sites.size()));
    pack_sites();
}

void PowerTree::pack_sites() {
    packed_.resize(order_.size());
    for (size_t k = 0; k < order_.size(); ++k) packed_[k] = {sites_[order_[k]], weights_[order_[k]]};
}

// Node `index` gets its subtree's nodes right after it, the left child's
// first, so the layout is fixed before any work and large subtrees are
// built in parallel (same tree, same bits, with any thread count).
void PowerTree::build(int index, int begin, int end) {
    Node& node = nodes_[index];
    node.begin = begin;
    node.end = end;
    node.lo = node.hi = sites_[order_[begin]];
    node.max_weight = weights_[order_[begin]];
    for (int k = begin; k < end; ++k) {
        node.lo = node.lo.cwiseMin(sites_[order_[k]]);
        node.hi = node.hi.cwiseMax(sites_[order_[k]]);
        node.max_weight = std::max(node.max_weight, weights_[order_[k]]);
    }
    if (end - begin <= kLeafSize) return;
    int axis = 0;
    (node.hi - node.lo).maxCoeff(&axis);
    const int middle = begin + (end - begin) / 2;
    // Ties broken by index: the same tree, and so the same bits, every time.
    std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end, [&](int a, int b) {
        return sites_[a][axis] != sites_[b][axis] ? sites_[a][axis] < sites_[b][axis] : a < b;
    });
    node.left = index + 1;
    node.right = index + 1 + subtree_nodes(middle - begin);
    const int left = node.left, right = node.right;  // `node` may not be touched from the tasks
    if (end - begin >= 8192) {
        tbb::parallel_invoke([&] { build(left, begin, middle); }, [&] { build(right, middle, end); });
    } else {
        build(left, begin, middle);
        build(right, middle, end);
    }
}

int PowerTree::nearest(const Vec3& x, int guess, std::vector<std::pair<double, int>>& stack) const {
    double best = guess >= 0 ? (x - sites_[guess]).squaredNorm() - weights_[guess] : INFINITY;
    int best_site = guess;
    if (nodes_.empty()) return best_site;
    auto bound = [&](int k) { return node_bound(k, x, x); };
    stack.assign(1, {bound(0), 0});
    while (!stack.empty()) {
        auto [node_bound, k] = stack.back();
        stack.pop_back();
        // Down the nearer child at once, the farther one kept for later;
        // ties are searched, so the smallest index wins among equal powers.
        while (node_bound <= best && nodes_[k].left >= 0) {
            const Node& node = nodes_[k];
            const double left = bound(node.left), right = bound(node.right);
            const bool left_first = left <= right;
            stack.emplace_back(left_first ? right : left, left_first ? node.right : node.left);
            node_bound = left_first ? left : right;
            k = left_first ? node.left : node.right;
        }
        if (node_bound > best) continue;
        const Node& leaf = nodes_[k];
        for (int i = leaf.begin; i < leaf.end; ++i) {
            const int j = order_[i];
            const double power = (x - packed_[i].x).squaredNorm() - packed_[i].w;
            if (power < best || (power == best && (best_site < 0 || j < best_site))) best = power, best_site = j;
        }
    }
    return best_site;
}

void PowerTree::collect_leaves(const Vec3& box_lo, const Vec3& box_hi, double bound, std::vector<int>& leaves,
                               std::vector<int>& stack) const {
    if (nodes_.empty()) return;
    stack.assign(1, 0);
    while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        if (node_bound(k, box_lo, box_hi) > bound) continue;
        const Node& node = nodes_[k];
        if (node.left < 0) {
            leaves.push_back(k);
        } else {
            stack.push_back(node.right);
            stack.push_back(node.left);
        }
    }
}

void PowerTree::collect_from_leaves(const std::vector<int>& leaves, const Vec3& box_lo, const Vec3& box_hi,
                                    double bound, std::vector<std::pair<double, int>>& out) const {
    for (const int k : leaves) {
        if (node_bound(k, box_lo, box_hi) > bound) continue;
        // Branch-free: about a third of the sites pass, in no pattern.
        const int begin = nodes_[k].begin, count = nodes_[k].end - begin;
        size_t size = out.size();
        out.resize(size + count);
        for (int i = begin; i < begin + count; ++i) {
            const double lower = box_distance_squared(box_lo, box_hi, packed_[i].x, packed_[i].x) - packed_[i].w;
            out[size] = {lower, order_[i]};
            size += lower <= bound;
        }
        out.resize(size);
    }
}

}  // namespace ccbn
