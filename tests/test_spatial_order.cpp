// The Morton order of points, and the diagram's independence of input order.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "rpd/restricted_power_diagram.h"
#include "sampling/random_surface_points.h"
#include "spatial/morton_order.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

double path_length(const std::vector<Vec3>& points, const std::vector<int>& order) {
    double length = 0;
    for (size_t k = 1; k < order.size(); ++k) length += (points[order[k]] - points[order[k - 1]]).norm();
    return length;
}

TEST(MortonOrder, IsAPermutationThatWalksShortSteps) {
    std::mt19937 engine(3);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Vec3> points(5000);
    for (Vec3& p : points) p = Vec3(u(engine), u(engine), u(engine));
    std::vector<int> order = morton_order(points);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> identity(points.size());
    std::iota(identity.begin(), identity.end(), 0);
    EXPECT_EQ(sorted, identity);
    // A random order steps about the mean distance of two random points
    // (~1.3 here); a space-filling curve steps about the spacing (~0.1).
    EXPECT_LT(path_length(points, order), 0.2 * path_length(points, identity));
}

TEST(MortonOrder, BreaksTiesByIndex) {
    std::vector<Vec3> points = {Vec3(1, 1, 1), Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(0, 0, 0)};
    EXPECT_EQ(morton_order(points), (std::vector<int>{1, 3, 0, 2}));
}

TEST(RestrictedPowerDiagram, DoesNotDependOnTheInputOrder) {
    SurfaceMesh mesh = test::icosphere(3);
    const int n = 400;
    std::vector<Vec3> sites = random_surface_points(mesh, n, 11);
    std::vector<double> weights(n);
    std::mt19937 engine(5);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for (double& w : weights) w = u(engine) * surface_area(mesh) / n;

    std::vector<int> shuffle(n);
    std::iota(shuffle.begin(), shuffle.end(), 0);
    std::shuffle(shuffle.begin(), shuffle.end(), engine);
    std::vector<Vec3> shuffled_sites(n);
    std::vector<double> shuffled_weights(n);
    for (int k = 0; k < n; ++k) shuffled_sites[k] = sites[shuffle[k]], shuffled_weights[k] = weights[shuffle[k]];

    RpdOptions options;
    options.keep_geometry = true;
    RestrictedPowerDiagram a = compute_restricted_power_diagram(mesh, sites, weights, options);
    RestrictedPowerDiagram b = compute_restricted_power_diagram(mesh, shuffled_sites, shuffled_weights, options);
    for (int k = 0; k < n; ++k) {
        EXPECT_EQ(a.capacity[shuffle[k]], b.capacity[k]);
        EXPECT_EQ(a.valence[shuffle[k]], b.valence[k]);
    }
    ASSERT_EQ(a.neighbours.size(), b.neighbours.size());
    for (size_t p = 0; p < a.neighbours.size(); ++p) {
        const NeighbourPair &x = a.neighbours[p], &y = b.neighbours[p];
        EXPECT_LT(x.i, x.j);
        EXPECT_EQ(std::minmax(x.i, x.j), std::minmax(shuffle[y.i], shuffle[y.j]));
        EXPECT_EQ(x.hessian, y.hessian);
    }
    ASSERT_EQ(a.pieces.size(), b.pieces.size());
    for (size_t p = 0; p < a.pieces.size(); ++p) EXPECT_EQ(a.pieces[p].site, shuffle[b.pieces[p].site]);
    for (size_t k = 0; k < a.piece_edge_labels.size(); ++k) {
        int label = b.piece_edge_labels[k];
        EXPECT_EQ(a.piece_edge_labels[k], label >= 0 ? shuffle[label] : label);
    }
}

}  // namespace
}  // namespace ccbn
