// The weight phase of CapacityOptimizer: one damped Newton iteration on the
// concave F(W) for fixed points, and the bridging of cells the Newton system
// cannot reach.
#include <algorithm>
#include <cmath>

#include "optimize/capacity_optimizer.h"
#include "optimize/newton_direction.h"
#include "rpd/lifted_sites.h"
#include "util/stopwatch.h"

namespace ccbn {
namespace {

constexpr int kMaxHalvings = 31;  // tau down to 2^-31
constexpr double kArmijo = 1e-4;

Eigen::VectorXd capacity_residual(const std::vector<double>& targets, const std::vector<double>& capacity) {
    Eigen::VectorXd r(targets.size());
    for (size_t i = 0; i < targets.size(); ++i) r[i] = targets[i] - capacity[i];
    return r;
}

}  // namespace

bool CapacityOptimizer::newton_iteration() {
    const Eigen::VectorXd residual = capacity_residual(targets_, rpd_.capacity);
    auto solve_start = Clock::now();
    NewtonDirection direction = newton_direction(rpd_, residual, setup_.params.solver);
    state_.timings.linear_solve += seconds_since(solve_start);

    const double negligible =
        std::max(1e-3 * residual.norm(), 0.1 * setup_.params.capacity_tolerance * total_mass_ / setup_.n);
    if (direction.unsolvable_norm > negligible && bridge_separated_cells(direction.piece_of_site, direction.pieces)) return true;

    const double norm = residual.norm();
    const double ascent = residual.dot(direction.dw);  // dF/dw = m^c - m
    for (int halving = 0; halving <= kMaxHalvings; ++halving) {
        const double tau = std::ldexp(1.0, -halving);
        std::vector<double> trial = weights_;
        for (size_t i = 0; i < trial.size(); ++i) trial[i] += tau * direction.dw[i];
        RestrictedPowerDiagram rpd = diagram_of(points_, trial);
        bool accept = false;
        if (setup_.params.step_rule == StepRule::DampedNewton) {
            double smallest = *std::min_element(rpd.capacity.begin(), rpd.capacity.end());
            accept = smallest >= eps0_ && capacity_residual(targets_, rpd.capacity).norm() <= (1 - tau / 2) * norm;
        } else {
            accept = functional(rpd, trial) >= state_.functional + kArmijo * tau * ascent;
        }
        if (accept) {
            weights_ = std::move(trial);
            rpd_ = std::move(rpd);
            update_measures();
            return true;
        }
        ++state_.line_search_halvings;
    }
    fail("the weight line search found no acceptable step (relative capacity std " +
         std::to_string(state_.capacity_rel_std) + ")");
    return false;
}

bool CapacityOptimizer::bridge_separated_cells(const std::vector<int>& piece_of_site, int pieces) {
    // A group of cells that touches no other cell (a hidden site, or the
    // cells on one component of the mesh) cannot gain mass through the
    // Newton system. Raise its weights together by the least amount that lets
    // one of them capture a mesh vertex owned by another group.
    const int n = setup_.n;
    std::vector<double> deficit(pieces, 0.0);
    for (int i = 0; i < n; ++i) deficit[piece_of_site[i]] += targets_[i] - rpd_.capacity[i];
    LiftedSites all(points_, weights_);
    std::vector<int> owner(mesh_.vertex_count());
    for (int v = 0; v < mesh_.vertex_count(); ++v) owner[v] = all.nearest(mesh_.positions[v]);

    const double needed = 0.1 * setup_.params.capacity_tolerance * total_mass_ / n;
    bool raised = false;
    std::vector<double> raised_weights = weights_;
    for (int piece = 0; piece < pieces; ++piece) {
        if (deficit[piece] <= needed) continue;
        std::vector<int> members;
        for (int i = 0; i < n; ++i)
            if (piece_of_site[i] == piece) members.push_back(i);
        std::vector<Vec3> x;
        std::vector<double> w;
        for (int i : members) x.push_back(points_[i]), w.push_back(weights_[i]);
        LiftedSites group(x, w);
        double lift = INFINITY;
        for (int v = 0; v < mesh_.vertex_count(); ++v) {
            if (piece_of_site[owner[v]] == piece) continue;
            const Vec3& p = mesh_.positions[v];
            int k = group.nearest(p);
            double gap = ((p - x[k]).squaredNorm() - w[k]) - ((p - points_[owner[v]]).squaredNorm() - weights_[owner[v]]);
            lift = std::min(lift, gap);
        }
        if (!std::isfinite(lift)) continue;
        for (int i : members) raised_weights[i] += lift + 0.05 * mean_cell_area_;
        raised = true;
    }
    if (!raised) return false;
    weights_ = std::move(raised_weights);
    ++state_.bridges;
    update_diagram();
    double smallest = *std::min_element(rpd_.capacity.begin(), rpd_.capacity.end());
    eps0_ = std::min(eps0_, 0.5 * std::max(smallest, 0.0));
    return true;
}

}  // namespace ccbn
