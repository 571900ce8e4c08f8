// The weight phase of CapacityOptimizer: one damped Newton iteration on the
// concave F(W) for fixed points, and the bridging of cells the Newton system
// cannot reach.
#include <algorithm>
#include <cmath>

#include "optimize/capacity_optimizer.h"
#include "optimize/newton_direction.h"
#include "optimize/newton_trial_weights.h"
#include "rpd/lifted_sites.h"
#include "util/stopwatch.h"

namespace ccbn {
namespace {

// Far below the tolerances anyone asks for, near where sums of thousands of
// triangle areas stop being exact in double precision.
constexpr double kPrecisionLimit = 1e-12;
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
    if (weight_solver_.kind() != setup_.params.solver) weight_solver_ = WeightSystemSolver(setup_.params.solver);
    // An inexact Newton step (Eisenstat and Walker's forcing term): a
    // residual of 1% of the relative capacity error keeps the convergence
    // superlinear, and the first, damped steps need no more than 1e-4.
    const double forcing = std::clamp(1e-2 * state_.capacity_rel_std, 1e-10, 1e-4);
    NewtonDirection direction = newton_direction(rpd_, residual, weight_solver_, forcing);
    state_.timings.linear_solve += seconds_since(solve_start);
    state_.solves = weight_solver_.stats();

    const double negligible =
        std::max(1e-3 * residual.norm(), 0.1 * setup_.params.capacity_tolerance * total_mass_ / setup_.n);
    if (direction.unsolvable_norm > negligible && bridge_separated_cells(direction.piece_of_site, direction.pieces)) return true;
    if (weight_line_search(direction.dw, /*newton=*/true, setup_.params.step_rule, setup_.params.max_step_halvings))
        return true;
    if (state_.capacity_rel_std < kPrecisionLimit) return false;  // rounding noise: nothing left to gain

    // The Newton direction found no step: where the Hessian is nearly
    // singular (cells that barely touch), it can be far off. The Jacobi-
    // scaled gradient r_i / L_ii is an ascent direction of the concave F
    // whatever the conditioning, so an Armijo step along it exists.
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(setup_.n);
    for (const NeighbourPair& p : rpd_.neighbours) diagonal[p.i] += p.hessian, diagonal[p.j] += p.hessian;
    Eigen::VectorXd gradient_step = Eigen::VectorXd::Zero(setup_.n);
    for (int i = 0; i < setup_.n; ++i)
        if (diagonal[i] > 0) gradient_step[i] = residual[i] / diagonal[i];
    if (!weight_line_search(gradient_step, /*newton=*/false, StepRule::Armijo, setup_.params.max_step_halvings))
        return false;
    ++state_.recoveries.gradient_steps;
    return true;
}

bool CapacityOptimizer::weight_line_search(const Eigen::VectorXd& dw, bool newton, StepRule rule, int max_halvings) {
    const Eigen::VectorXd residual = capacity_residual(targets_, rpd_.capacity);
    const double norm = residual.norm();
    const double ascent = residual.dot(dw);  // dF/dw = m^c - m
    if (!(ascent > 0)) return false;
    // Damped stages accept about the same step several iterations running:
    // start at twice the last accepted one instead of at 1, which saves a
    // diagram per halving; when that first try was accepted, the next
    // search starts at 1 again, so the step can grow at once.
    auto trial_weights = [&](double tau) {
        if (newton) return newton_trial_weights(rpd_, weights_, dw, targets_, tau);
        std::vector<double> trial = weights_;
        for (size_t i = 0; i < trial.size(); ++i) trial[i] += tau * dw[i];
        return trial;
    };
    const int first = rule == setup_.params.step_rule ? weight_halving_hint_ : 0;
    for (int halving = first; halving <= std::max(first, max_halvings); ++halving) {
        const double tau = std::ldexp(1.0, -halving);
        std::vector<double> trial = trial_weights(tau);
        RestrictedPowerDiagram rpd = diagram_of(points_, trial);
        const double smallest = *std::min_element(rpd.capacity.begin(), rpd.capacity.end());
        bool accept = smallest >= eps0_;
        if (accept && rule == StepRule::DampedNewton)
            accept = capacity_residual(targets_, rpd.capacity).norm() <= (1 - tau / 2) * norm;
        else if (accept)
            accept = functional(rpd, trial) >= state_.functional + kArmijo * tau * ascent;
        if (accept) {
            if (rule == setup_.params.step_rule) weight_halving_hint_ = halving == first ? 0 : std::max(0, halving - 1);
            weights_ = std::move(trial);
            rpd_ = std::move(rpd);
            update_measures();
            return true;
        }
        ++state_.line_search_halvings;
    }
    return false;
}

void CapacityOptimizer::weights_stuck() {
    ++state_.recoveries.stuck_weight_phases;
    if (state_.phase == Phase::Weights) {
        // The last vertex phase took the points where the weights cannot
        // follow. Take up the best state again and finish from there.
        restore_best();
        start_weight_phase(Phase::FinalWeights, true);
        return;
    }
    const std::string where = "no weight step improves the capacities";
    finish_short(where + (state_.capacity_rel_std < kPrecisionLimit ? ", the limit of double precision" : ""));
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
