// The power tree's searches against brute force over every site.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "rpd/power_tree.h"

namespace ccbn {
namespace {

struct Sites {
    std::vector<Vec3> x;
    std::vector<double> w;
};

/// Sites in the unit cube; weights up to `spread` squared cube sides, some
/// negative, so that far sites with large weights matter too.
Sites random_sites(int n, double spread, std::mt19937& engine) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Sites s;
    for (int i = 0; i < n; ++i) {
        s.x.emplace_back(unit(engine), unit(engine), unit(engine));
        s.w.push_back(spread * (unit(engine) - 0.3));
    }
    return s;
}

std::vector<std::pair<double, int>> brute_force_collect(const Sites& s, const Vec3& lo, const Vec3& hi, double bound) {
    std::vector<std::pair<double, int>> out;
    for (size_t j = 0; j < s.x.size(); ++j) {
        const double lower = box_distance_squared(lo, hi, s.x[j], s.x[j]) - s.w[j];
        if (lower <= bound) out.emplace_back(lower, static_cast<int>(j));
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::pair<double, int>> tree_collect(const PowerTree& tree, const std::vector<int>& leaves, const Vec3& lo,
                                                 const Vec3& hi, double bound) {
    std::vector<std::pair<double, int>> out;
    tree.collect_from_leaves(leaves, lo, hi, bound, out);
    std::sort(out.begin(), out.end());
    return out;
}

TEST(PowerTree, LeavesOfABoxHoldEverySiteBelowTheBound) {
    std::mt19937 engine(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (double spread : {0.0, 1e-3, 0.5}) {
        const Sites s = random_sites(3000, spread, engine);
        const PowerTree tree(s.x, s.w);
        std::vector<int> leaves, stack;
        int nonempty = 0;
        for (int q = 0; q < 200; ++q) {
            const Vec3 a(unit(engine), unit(engine), unit(engine));
            const Vec3 lo = a, hi = a + 0.05 * Vec3(unit(engine), unit(engine), unit(engine));
            const double bound = 0.002 * unit(engine) - 0.5 * spread * unit(engine);
            leaves.clear();
            tree.collect_leaves(lo, hi, bound, leaves, stack);
            const auto expected = brute_force_collect(s, lo, hi, bound);
            EXPECT_EQ(tree_collect(tree, leaves, lo, hi, bound), expected) << "spread " << spread << " query " << q;
            nonempty += !expected.empty();
        }
        EXPECT_GT(nonempty, 20) << "the queries must find sites for the test to mean anything";
    }
}

// The clipper searches once for a block of triangles and then per triangle
// among the leaves found: a smaller box with a smaller bound inside the
// block's must give exactly what its own search would.
TEST(PowerTree, LeavesOfALargerBoxServeASmallerOne) {
    std::mt19937 engine(12);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Sites s = random_sites(5000, 1e-3, engine);
    const PowerTree tree(s.x, s.w);
    std::vector<int> block_leaves, own_leaves, stack;
    for (int q = 0; q < 100; ++q) {
        const Vec3 lo(unit(engine), unit(engine), unit(engine));
        const Vec3 hi = lo + 0.1 * Vec3::Ones();
        const double block_bound = 0.003;
        block_leaves.clear();
        tree.collect_leaves(lo, hi, block_bound, block_leaves, stack);
        for (int k = 0; k < 5; ++k) {
            const Vec3 sub_lo = lo + 0.05 * Vec3(unit(engine), unit(engine), unit(engine));
            const Vec3 sub_hi = sub_lo + 0.05 * Vec3(unit(engine), unit(engine), unit(engine));
            const double bound = block_bound * unit(engine);
            own_leaves.clear();
            tree.collect_leaves(sub_lo, sub_hi, bound, own_leaves, stack);
            const auto expected = brute_force_collect(s, sub_lo, sub_hi, bound);
            EXPECT_EQ(tree_collect(tree, block_leaves, sub_lo, sub_hi, bound), expected);
            EXPECT_EQ(tree_collect(tree, own_leaves, sub_lo, sub_hi, bound), expected);
            EXPECT_LE(own_leaves.size(), block_leaves.size());
        }
    }
}

TEST(PowerTree, NearestIsThePowerNearestSiteWithTiesToTheSmallestIndex) {
    std::mt19937 engine(13);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Sites s = random_sites(2000, 1e-2, engine);
    s.x.push_back(s.x[5]), s.w.push_back(s.w[5]);  // a duplicate: the tie goes to 5
    const PowerTree tree(s.x, s.w);
    std::vector<std::pair<double, int>> stack;
    auto brute_force = [&](const Vec3& p) {
        int best = 0;
        for (size_t j = 1; j < s.x.size(); ++j)
            if ((p - s.x[j]).squaredNorm() - s.w[j] < (p - s.x[best]).squaredNorm() - s.w[best]) best = static_cast<int>(j);
        return best;
    };
    for (int q = 0; q < 500; ++q) {
        const Vec3 p(unit(engine), unit(engine), unit(engine));
        const int guess = q % 3 == 0 ? -1 : static_cast<int>(engine() % s.x.size());
        EXPECT_EQ(tree.nearest(p, guess, stack), brute_force(p));
    }
    EXPECT_EQ(tree.nearest(s.x[5], -1, stack), brute_force(s.x[5]));
}

}  // namespace
}  // namespace ccbn
