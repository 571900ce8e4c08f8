// The vertex phase of CapacityOptimizer: with the weights fixed, move the
// points to lower F: a Lloyd step to the weighted barycenters, or one L-BFGS
// iteration on F with tangent gradients; points go back onto the surface.

#include "optimize/capacity_optimizer.h"

#include <algorithm>
#include <cmath>

#include "analysis/capacity_statistics.h"

#include "features/feature_snapping.h"
#include "util/stopwatch.h"

namespace ccbn {
namespace {

constexpr int kMaxBacktracks = 8;

constexpr double kArmijo = 1e-4;


}  // namespace

Eigen::VectorXd CapacityOptimizer::tangent_gradient() const {
    Eigen::VectorXd g(3 * points_.size());
    for (size_t i = 0; i < points_.size(); ++i) {
        Vec3 gi = 2 * rpd_.capacity[i] * (points_[i] - rpd_.barycenter(i, points_[i]));
        Vec3 normal = triangle_normal(mesh_, point_triangle_[i]);
        g.segment<3>(3 * i) = gi - gi.dot(normal) * normal;
    }
    // A pinned point is not a variable: F has no gradient in it, and the
    // convergence test (|grad_x F| < delta_x) is over the free points.
    for (size_t i = 0; i < setup_.pinned.size(); ++i)
        if (setup_.pinned[i]) g.segment<3>(3 * i).setZero();
    return g;
}

double CapacityOptimizer::functional(const RestrictedPowerDiagram& rpd, const std::vector<double>& w) const {
    double f = 0;
    for (size_t i = 0; i < w.size(); ++i) f += rpd.energy[i] - w[i] * (rpd.capacity[i] - targets_[i]);
    return f;
}

void CapacityOptimizer::move_points(const std::vector<Vec3>& proposed) {
    auto start = Clock::now();
    std::vector<SurfacePoint> from(points_.size());
    for (size_t i = 0; i < from.size(); ++i) from[i] = {points_[i], point_triangle_[i]};
    std::vector<SurfacePoint> projected = projector().closest_all(proposed, from);
    for (size_t i = 0; i < projected.size(); ++i) {
        if (i < setup_.pinned.size() && setup_.pinned[i]) continue;  // every move comes through here
        points_[i] = projected[i].position;
        point_triangle_[i] = projected[i].triangle;
    }
    state_.timings.projection += seconds_since(start);
}

double CapacityOptimizer::blow_up_error() const { return std::max(9.0, 180 * setup_.params.max_vertex_drift); }

bool CapacityOptimizer::capacities_acceptable(const RestrictedPowerDiagram& rpd, double max_error_before) const {
    const CapacityStatistics stats = capacity_statistics(rpd.capacity, targets_);
    return stats.max_relative_error <= std::max(blow_up_error(), 2 * max_error_before);
}

void CapacityOptimizer::lloyd_iteration() {
    // With weights, the step goes the whole way to the barycenters of the
    // cells the weight phase left, however much a cell then holds under
    // those weights: the next weight phase, the final one too, starts from
    // zero weights (Algorithm 1, line 6), and a vertex phase ends once the
    // capacities drift. Shortening steps
    // that blew a cell up, as the optimizer once did, kept the points from
    // following a varying density and from leaving thin necks (2000 points
    // on the hard meshes of tests/hard_meshes.py, 3 seeds: 29% fewer steps,
    // F as low or lower in 62 of 63 runs, up to 90% lower on the dumbbells).
    std::vector<Vec3> barycenters(points_.size());
    for (size_t i = 0; i < points_.size(); ++i) barycenters[i] = rpd_.barycenter(i, points_[i]);
    snap_to_features(barycenters);
    move_points(barycenters);
    update_diagram();
}

void CapacityOptimizer::snap_to_features(std::vector<Vec3>& proposed) {
    if (!setup_.features || setup_.features->empty()) return;
    FeatureTargets targets = feature_targets(mesh_, *setup_.features, rpd_, points_, weights_);
    for (size_t i = 0; i < proposed.size(); ++i)
        if (targets.on_feature[i]) proposed[i] = targets.target[i];
    on_feature_ = std::move(targets.on_feature);
    state_.feature_points = static_cast<int>(std::count(on_feature_.begin(), on_feature_.end(), 1));
    state_.corner_points = targets.corner_points;
}

void CapacityOptimizer::lbfgs_iteration() {
    const Eigen::VectorXd g = tangent_gradient();
    const Eigen::VectorXd x = flatten(points_);
    // H0 = diag(1 / 2 m_i): the first step is the Lloyd step.
    Eigen::VectorXd scale(g.size());
    for (size_t i = 0; i < points_.size(); ++i)
        scale.segment<3>(3 * i).setConstant(0.5 / std::max(rpd_.capacity[i], 1e-3 * targets_[i]));
    Eigen::VectorXd d = lbfgs_.direction(g, scale);
    if (g.dot(d) >= 0) {
        lbfgs_.clear();
        d = lbfgs_.direction(g, scale);
    }
    const std::vector<Vec3> saved_points = points_;
    const std::vector<int> saved_triangles = point_triangle_;
    const double f0 = state_.functional;
    for (int attempt = 0; attempt < kMaxBacktracks; ++attempt) {
        const double tau = std::ldexp(1.0, -attempt);
        std::vector<Vec3> proposed(points_.size());
        for (size_t i = 0; i < points_.size(); ++i) proposed[i] = saved_points[i] + tau * d.segment<3>(3 * i);
        move_points(proposed);
        RestrictedPowerDiagram rpd = diagram_of(points_, weights_);
        if (functional(rpd, weights_) <= f0 + kArmijo * tau * g.dot(d) &&
            (state_.phase != Phase::Vertices || capacities_acceptable(rpd, state_.capacity_max_rel_err))) {
            rpd_ = std::move(rpd);
            update_measures();
            lbfgs_.push(flatten(points_) - x, tangent_gradient() - g);
            if (setup_.features) {
                // The quasi-Newton step ignores the curves: put the feature points back on them.
                std::vector<Vec3> snapped = points_;
                snap_to_features(snapped);
                move_points(snapped);
                update_diagram();
                lbfgs_.clear();
            }
            return;
        }
        points_ = saved_points;
        point_triangle_ = saved_triangles;
    }
    // No decrease along the quasi-Newton direction: fall back to Lloyd.
    lbfgs_.clear();
    lloyd_iteration();
}

}  // namespace ccbn
