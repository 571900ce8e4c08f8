// The candidate grid against brute force: every candidate near enough to
// cut a piece must be visited, once, whatever the reach does meanwhile.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>

#include "rpd/candidate_grid.h"

namespace ccbn {
namespace {

struct Candidates {
    std::vector<Vec3> sites;
    std::vector<double> weights;
    std::vector<std::pair<double, int>> list;  ///< (lower bound, site), as the clipper gives them
    Vec3 normal;
};

/// Sites near a tilted plane (some well off it), a few far out, with
/// random weights; the candidate list takes them in a shuffled order.
Candidates random_candidates(int n, unsigned seed) {
    std::mt19937 engine(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    Candidates c;
    c.normal = Vec3(0.3, -0.5, 0.8).normalized();
    const Vec3 a = c.normal.unitOrthogonal(), b = c.normal.cross(a);
    for (int i = 0; i < n; ++i) {
        const double off = i % 7 == 0 ? 0.5 : 0.02;
        const double scale = i % 11 == 0 ? 3 : 1;
        c.sites.push_back(scale * (u(engine) * a + 0.4 * u(engine) * b) + off * u(engine) * c.normal);
        c.weights.push_back(0.01 * u(engine));
        c.list.push_back({u(engine), i});
    }
    std::shuffle(c.list.begin(), c.list.end(), engine);
    return c;
}

TEST(CandidateGrid, VisitsEveryCandidateWithinTheReachOnce) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const Candidates c = random_candidates(seed % 2 ? 40 : 300, seed);
        CandidateGrid grid;
        grid.build(c.list, c.sites, c.weights, c.normal);
        for (const double reach : {0.05, 0.2, 0.7}) {
            for (int s = 0; s < static_cast<int>(c.sites.size()); s += 3) {
                std::vector<int> seen(c.sites.size(), 0);
                grid.visit_near(c.sites[s], [&](double d2, double, double) { return d2 >= reach * reach; }, [&](double lower, int j) {
                    ++seen[j];
                    const auto it = std::find(c.list.begin(), c.list.end(), std::make_pair(lower, j));
                    EXPECT_NE(it, c.list.end()) << "a visit must carry the candidate's own lower bound";
                    return true;
                });
                for (size_t j = 0; j < c.sites.size(); ++j) {
                    EXPECT_LE(seen[j], 1) << "site " << j << " visited twice";
                    if ((c.sites[j] - c.sites[s]).norm() < reach) {
                        EXPECT_EQ(seen[j], 1) << "seed " << seed << ", reach " << reach << ": site " << j
                                              << " within reach of " << s << " not visited";
                    }
                }
            }
        }
    }
}

TEST(CandidateGrid, AShrinkingReachStillFindsEverythingWithinItsLastValue) {
    const Candidates c = random_candidates(400, 9);
    CandidateGrid grid;
    grid.build(c.list, c.sites, c.weights, c.normal);
    for (int s = 0; s < 400; s += 7) {
        double reach = 2.0;
        std::vector<int> seen(c.sites.size(), 0);
        grid.visit_near(c.sites[s], [&](double d2, double, double) { return d2 >= reach * reach; }, [&](double, int j) {
            ++seen[j];
            reach = std::max(0.15, reach * 0.7);  // as a piece shrinks with every cut
            return true;
        });
        for (size_t j = 0; j < c.sites.size(); ++j)
            if ((c.sites[j] - c.sites[s]).norm() < reach) {
                EXPECT_EQ(seen[j], 1) << "site " << j << " from " << s;
            }
    }
}

TEST(CandidateGrid, AReachThatGrowsWithTheWeightFindsTheHeavySitesFarOut) {
    // As the clipper asks: sites of weight w reach d < R + sqrt(R^2 + w - w_s).
    Candidates c = random_candidates(300, 12);
    std::mt19937 engine(3);
    for (size_t j = 0; j < c.weights.size(); j += 13) c.weights[j] = 0.5 * std::generate_canonical<double, 53>(engine);
    CandidateGrid grid;
    grid.build(c.list, c.sites, c.weights, c.normal);
    const double r = 0.1;
    auto reaches = [&](double d, double w, double ws) { return r * r + w - ws >= 0 && d < r + std::sqrt(r * r + w - ws); };
    for (int s = 0; s < 300; s += 5) {
        const double ws = c.weights[s];
        std::vector<int> seen(c.sites.size(), 0);
        grid.visit_near(c.sites[s], [&](double d2, double w, double) { return !reaches(std::sqrt(d2), w, ws); },
                        [&](double, int j) { return ++seen[j], true; });
        for (size_t j = 0; j < c.sites.size(); ++j) {
            if (reaches((c.sites[j] - c.sites[s]).norm(), c.weights[j], ws)) {
                EXPECT_EQ(seen[j], 1) << "site " << j << " (weight " << c.weights[j] << ") from " << s;
            }
        }
    }
}

TEST(CandidateGrid, StopsAtOnceWhenTheVisitSaysSo) {
    const Candidates c = random_candidates(200, 4);
    CandidateGrid grid;
    grid.build(c.list, c.sites, c.weights, c.normal);
    int visits = 0;
    grid.visit_near(c.sites[0], [](double d2, double, double) { return d2 >= 100.0; }, [&](double, int) { return ++visits < 5; });
    EXPECT_EQ(visits, 5);
}

TEST(CandidateGrid, HandlesCandidatesThatAllShareACoordinate) {
    // No extent along one axis (or any): every site must land in a bucket.
    Candidates c;
    c.normal = Vec3(0, 0, 1);
    for (int i = 0; i < 50; ++i) {
        c.sites.push_back(i % 2 ? Vec3(0.01 * i, 0, 0) : Vec3(0, 0, 0));
        c.weights.push_back(0);
        c.list.push_back({0.0, i});
    }
    CandidateGrid grid;
    grid.build(c.list, c.sites, c.weights, c.normal);
    int visits = 0;
    grid.visit_near(Vec3(0, 0, 0), [](double d2, double, double) { return d2 >= 1.0; }, [&](double, int) { return ++visits, true; });
    EXPECT_EQ(visits, 50);
}

}  // namespace
}  // namespace ccbn
