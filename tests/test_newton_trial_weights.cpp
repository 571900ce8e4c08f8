// The shaped trials of a damped Newton step: exact where a cell keeps its
// shape as it grows, and first order where cells are near their targets.
#include <gtest/gtest.h>

#include <cmath>

#include "optimize/newton_trial_weights.h"
#include "rpd/restricted_power_diagram.h"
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

/// The centre's cell of `hexagon` with a first-order step towards `target`:
/// dw moves only the centre, by what the Hessian says its cell needs, and
/// the ring's targets are what they hold.
struct FirstOrderStep {
    RestrictedPowerDiagram rpd;
    std::vector<double> targets;
    Eigen::VectorXd dw = Eigen::VectorXd::Zero(7);

    FirstOrderStep(const Hexagon& hexagon, double target)
        : rpd(compute_restricted_power_diagram(hexagon.mesh, hexagon.sites, hexagon.weights)), targets(rpd.capacity) {
        targets[0] = target;
        double diagonal = 0;
        for (const NeighbourPair& p : rpd.neighbours)
            if (p.i == 0 || p.j == 0) diagonal += p.hessian;
        dw[0] = (target - rpd.capacity[0]) / diagonal;
    }
};

TEST(NewtonTrialWeights, ACellThatKeepsItsShapeReachesItsTargetExactly) {
    const double start = 0.02;  // a fifth of the target's inradius: 1/25 of its area
    Hexagon hexagon(start);
    const double target = Hexagon::area(0.1);
    const FirstOrderStep first(hexagon, target);
    ASSERT_NEAR(first.rpd.capacity[0], Hexagon::area(start), 1e-12);
    for (double tau : {1.0, 0.5, 0.25}) {  // trial targets 25, 13 and 7 times the cell
        const double trial_target = first.rpd.capacity[0] + tau * (target - first.rpd.capacity[0]);
        const std::vector<double> shaped = newton_trial_weights(first.rpd, hexagon.weights, first.dw, first.targets, tau);
        for (int j = 1; j < 7; ++j) EXPECT_EQ(shaped[j], 0.0) << "the ring's cells are at their targets";
        const RestrictedPowerDiagram after = compute_restricted_power_diagram(hexagon.mesh, hexagon.sites, shaped);
        EXPECT_NEAR(after.capacity[0] / trial_target, 1.0, 1e-9) << "tau " << tau;
    }
    std::vector<double> plain = hexagon.weights;
    plain[0] += first.dw[0];
    const RestrictedPowerDiagram first_order = compute_restricted_power_diagram(hexagon.mesh, hexagon.sites, plain);
    EXPECT_GT(first_order.capacity[0] / target, 2.0) << "the first-order step overshoots by far";
}

TEST(NewtonTrialWeights, CellsNearTheirTargetsTakeTheFirstOrderStep) {
    // Growing 4 times or less, or shrinking: w + tau dw, to the bit.
    for (double start : {0.06, 0.16}) {  // 0.36 and 2.56 times the target's area
        Hexagon hexagon(start);
        const FirstOrderStep first(hexagon, Hexagon::area(0.1));
        for (double tau : {1.0, 0.5}) {
            const std::vector<double> trial = newton_trial_weights(first.rpd, hexagon.weights, first.dw, first.targets, tau);
            for (int i = 0; i < 7; ++i) EXPECT_EQ(trial[i], hexagon.weights[i] + tau * first.dw[i]) << start << " " << tau;
        }
    }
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
