#pragma once
// Union-find over 0..n-1 with path halving: the connected components of
// meshes, cells and fans.
#include <numeric>
#include <vector>

namespace ccbn {

class DisjointSets {
public:
    explicit DisjointSets(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
    int find(int x) {
        while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
        return x;
    }
    void join(int a, int b) { parent_[find(a)] = find(b); }

private:
    std::vector<int> parent_;
};

}  // namespace ccbn
