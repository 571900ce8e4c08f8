#pragma once
// Test systems shaped like the weight phase's: shifted weighted Laplacians
// of a triangulated grid, and random right-hand sides.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace ccbn::test {

struct GridLaplacian {
    int width = 0, height = 0;
    double lightest = 0.5, heaviest = 2.0;  ///< edge weights drawn from [lightest, heaviest]
    double shift = 1e-6;                    ///< added to the diagonal: definite
    bool shuffled = false;                  ///< nodes numbered at random, so that the ordering matters
};

/// The Laplacian of a width x height grid with one diagonal per square (the
/// shape of a diagram's Hessian).
inline Eigen::SparseMatrix<double> grid_laplacian(const GridLaplacian& grid, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const int n = grid.width * grid.height;
    std::vector<int> label(n);
    for (int i = 0; i < n; ++i) label[i] = i;
    if (grid.shuffled) std::shuffle(label.begin(), label.end(), rng);
    std::uniform_real_distribution<double> weight(grid.lightest, grid.heaviest);
    std::vector<Eigen::Triplet<double>> entries;
    std::vector<double> diagonal(n, grid.shift);
    auto edge = [&](int a, int b) {
        const double c = weight(rng);
        a = label[a], b = label[b];
        entries.emplace_back(a, b, -c), entries.emplace_back(b, a, -c);
        diagonal[a] += c, diagonal[b] += c;
    };
    for (int y = 0; y < grid.height; ++y)
        for (int x = 0; x < grid.width; ++x) {
            const int i = y * grid.width + x;
            if (x + 1 < grid.width) edge(i, i + 1);
            if (y + 1 < grid.height) edge(i, i + grid.width);
            if (x + 1 < grid.width && y + 1 < grid.height) edge(i, i + grid.width + 1);
        }
    for (int i = 0; i < n; ++i) entries.emplace_back(i, i, diagonal[i]);
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(entries.begin(), entries.end());
    return L;
}

inline Eigen::VectorXd random_vector(int n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = normal(rng);
    return b;
}

}  // namespace ccbn::test
