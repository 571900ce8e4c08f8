// The shaped trials of a damped Newton step: exact where a cell keeps its
// shape as it grows or shrinks, and a second-order change near the targets.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "optimize/newton_trial_weights.h"
#include "rpd/restricted_power_diagram.h"
#include "sampling/random_surface_points.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

// A site at the centre of a flat square and six at distance d around it:
// with the ring's weights 0 and the centre's w, the centre's cell is the
// regular hexagon of inradius r = (d^2 + w) / (2 d), which keeps its shape
// as w changes. Its area is 2 sqrt(3) r^2.
struct Hexagon {
    static constexpr double d = 0.2;
    SurfaceMesh mesh = test::rectangle(2, 2);
    std::vector<Vec3> sites;
    std::vector<double> weights;

    explicit Hexagon(double inradius) {
        const Vec3 centre(1, 1, 0);
        sites.push_back(centre);
        for (int k = 0; k < 6; ++k)
            sites.push_back(centre + d * Vec3(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0));
        weights.assign(7, 0.0);
        weights[0] = 2 * d * inradius - d * d;
    }
    static double area(double inradius) { return 2 * std::sqrt(3.0) * inradius * inradius; }
};

TEST(NewtonTrialWeights, ACellThatKeepsItsShapeReachesItsTargetExactly) {
    for (double start : {0.02, 0.16}) {  // a tenth of the target's inradius, and 1.6 times it
        Hexagon hexagon(start);
        const RestrictedPowerDiagram rpd = compute_restricted_power_diagram(hexagon.mesh, hexagon.sites, hexagon.weights);
        ASSERT_NEAR(rpd.capacity[0], Hexagon::area(start), 1e-12);
        const double target = Hexagon::area(0.1);
        // The ring is where it should be; only the centre's weight moves, by
        // what the first-order model says its cell needs.
        std::vector<double> targets = rpd.capacity;
        targets[0] = target;
        double diagonal = 0;
        for (const NeighbourPair& p : rpd.neighbours)
            if (p.i == 0 || p.j == 0) diagonal += p.hessian;
        Eigen::VectorXd dw = Eigen::VectorXd::Zero(7);
        dw[0] = (target - rpd.capacity[0]) / diagonal;

        for (double tau : {1.0, 0.5, 0.25}) {
            const double trial_target = rpd.capacity[0] + tau * (target - rpd.capacity[0]);
            const std::vector<double> shaped = newton_trial_weights(rpd, hexagon.weights, dw, targets, tau);
            for (int j = 1; j < 7; ++j) EXPECT_EQ(shaped[j], 0.0) << "the ring's cells are at their targets";
            const RestrictedPowerDiagram after = compute_restricted_power_diagram(hexagon.mesh, hexagon.sites, shaped);
            EXPECT_NEAR(after.capacity[0] / trial_target, 1.0, 1e-9) << "start " << start << " tau " << tau;

        }
        std::vector<double> plain = hexagon.weights;
        plain[0] += dw[0];
        const RestrictedPowerDiagram first_order = compute_restricted_power_diagram(hexagon.mesh, hexagon.sites, plain);
        EXPECT_GT(std::abs(first_order.capacity[0] / target - 1), 0.2) << "the first-order step misses by far";
    }
}

TEST(NewtonTrialWeights, NearTheTargetsTheChangeIsOfSecondOrder) {
    const SurfaceMesh mesh = test::icosphere(3);
    const int n = 300;
    const std::vector<Vec3> x = random_surface_points(mesh, n, 4);
    const std::vector<double> w(n, 0.0);
    const RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, x, w);
    std::mt19937 engine(9);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::VectorXd noise(n), direction(n);
    for (int i = 0; i < n; ++i) noise[i] = u(engine), direction[i] = u(engine);
    const double cell = surface_area(mesh) / n;

    // Targets off by eps and a step of size eps: the shaped and plain trials
    // differ by O(eps^2), so ten times smaller eps, a hundred times closer.
    auto largest_change = [&](double eps) {
        std::vector<double> targets(n);
        for (int i = 0; i < n; ++i) targets[i] = rpd.capacity[i] * (1 + eps * noise[i]);
        const Eigen::VectorXd dw = eps * cell * direction;
        const std::vector<double> shaped = newton_trial_weights(rpd, w, dw, targets, 1.0);
        double largest = 0;
        for (int i = 0; i < n; ++i) largest = std::max(largest, std::abs(shaped[i] - dw[i]));
        return largest / cell;
    };
    const double coarse = largest_change(1e-2), fine = largest_change(1e-3);
    EXPECT_GT(coarse, 0);
    EXPECT_LT(fine, 0.02 * coarse) << coarse << " " << fine;
}

TEST(NewtonTrialWeights, EmptyCellsTakeThePlainStep) {
    Hexagon hexagon(0.05);
    hexagon.weights[0] = -1;  // hidden under the ring
    const RestrictedPowerDiagram rpd = compute_restricted_power_diagram(hexagon.mesh, hexagon.sites, hexagon.weights);
    ASSERT_EQ(rpd.capacity[0], 0.0);
    Eigen::VectorXd dw = Eigen::VectorXd::Constant(7, 0.01);
    dw[0] = 0.5;
    std::vector<double> targets(7, Hexagon::area(0.1));
    const std::vector<double> shaped = newton_trial_weights(rpd, hexagon.weights, dw, targets, 0.5);
    EXPECT_EQ(shaped[0], -1 + 0.25);
}

}  // namespace
}  // namespace ccbn
