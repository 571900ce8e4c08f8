#include "optimize/variational_sampler.h"

#include <cmath>

#include "optimize/lbfgs_memory.h"
#include "spatial/surface_projector.h"

namespace ccbn {
namespace {

constexpr int kMaxBacktracks = 10;
constexpr double kArmijo = 1e-4;

std::vector<Vec3> positions(const std::vector<SurfacePoint>& points) {
    std::vector<Vec3> x;
    x.reserve(points.size());
    for (const SurfacePoint& p : points) x.push_back(p.position);
    return x;
}

/// The energy and its gradient in the tangent planes of the points' triangles.
class Objective {
public:
    Objective(const SurfaceMesh& mesh, double capacity_weight)
        : mesh_(mesh), lambda_(capacity_weight), area_(surface_area(mesh)), mass_(density_integral(mesh)) {}

    VariationalEnergy evaluate(const std::vector<SurfacePoint>& points, Eigen::VectorXd* h0_scale) const {
        std::vector<Vec3> x = positions(points);
        RestrictedPowerDiagram voronoi = compute_restricted_power_diagram(mesh_, x, std::vector<double>(x.size(), 0.0));
        VariationalEnergy e = variational_energy(voronoi, x, lambda_, area_, mass_);
        const double mean = mass_ / x.size();
        for (size_t i = 0; i < x.size(); ++i) {
            Vec3 normal = triangle_normal(mesh_, points[i].triangle);
            Vec3 g = e.gradient.segment<3>(3 * i);
            e.gradient.segment<3>(3 * i) = g - g.dot(normal) * normal;
            // H0 = diag(1 / 2 m_i): the first step of CVT is the Lloyd step.
            if (h0_scale) h0_scale->segment<3>(3 * i).setConstant(0.5 / std::max(voronoi.capacity[i], 1e-3 * mean));
        }
        return e;
    }

private:
    const SurfaceMesh& mesh_;
    double lambda_, area_, mass_;
};

}  // namespace

VariationalEnergy variational_energy(const RestrictedPowerDiagram& voronoi, const std::vector<Vec3>& x,
                                     double capacity_weight, double area, double mass) {
    const int n = static_cast<int>(x.size());
    const double mean = mass / n, scale = capacity_weight * area / mass;
    VariationalEnergy e;
    e.gradient.setZero(3 * n);
    for (int i = 0; i < n; ++i) {
        const double m = voronoi.capacity[i];
        e.value += voronoi.energy[i] + scale * (m - mean) * (m - mean);
        e.gradient.segment<3>(3 * i) = 2 * m * (x[i] - voronoi.barycenter(i, x[i]));
    }
    if (scale == 0) return e;
    // dm_i/dx_j = 2 (H_ij x_j - M_ij) across the shared bisector, and
    // dm_i/dx_i = 2 sum_j (M_ij - H_ij x_i); so the chain rule through
    // sum_k (m_k - mean)^2 leaves one term per pair and side.
    for (const NeighbourPair& p : voronoi.neighbours) {
        const double difference = voronoi.capacity[p.i] - voronoi.capacity[p.j];
        e.gradient.segment<3>(3 * p.i) += 4 * scale * difference * (p.bisector_moment - p.hessian * x[p.i]);
        e.gradient.segment<3>(3 * p.j) -= 4 * scale * difference * (p.bisector_moment - p.hessian * x[p.j]);
    }
    return e;
}

VariationalResult optimize_variational(const SurfaceMesh& mesh, std::vector<Vec3> start, const VariationalParams& params,
                                       const std::function<void(int, double)>& progress) {
    SurfaceProjector projector(mesh);
    Objective objective(mesh, params.capacity_weight);
    std::vector<SurfacePoint> points = projector.closest_all(start);
    Eigen::VectorXd scale(3 * points.size());
    VariationalEnergy current = objective.evaluate(points, &scale);
    VariationalResult result;
    result.energy.push_back(current.value);
    LbfgsMemory memory;
    for (int iteration = 1; iteration <= params.iterations; ++iteration) {
        Eigen::VectorXd d = memory.direction(current.gradient, scale);
        if (current.gradient.dot(d) >= 0) {
            memory.clear();
            d = memory.direction(current.gradient, scale);
        }
        const Eigen::VectorXd x0 = flatten(positions(points));
        const double slope = current.gradient.dot(d);
        bool accepted = false;
        for (int attempt = 0; attempt < kMaxBacktracks && !accepted; ++attempt) {
            const double tau = std::ldexp(1.0, -attempt);
            std::vector<Vec3> proposed(points.size());
            for (size_t i = 0; i < points.size(); ++i) proposed[i] = x0.segment<3>(3 * i) + tau * d.segment<3>(3 * i);
            std::vector<SurfacePoint> moved = projector.closest_all(proposed, points);
            Eigen::VectorXd moved_scale(scale.size());
            VariationalEnergy trial = objective.evaluate(moved, &moved_scale);
            if (trial.value <= current.value + kArmijo * tau * slope) {
                memory.push(flatten(positions(moved)) - x0, trial.gradient - current.gradient);
                points = std::move(moved);
                current = std::move(trial);
                scale = std::move(moved_scale);
                accepted = true;
            }
        }
        if (!accepted) {
            if (memory.empty()) break;  // not even the scaled gradient step descends: converged
            memory.clear();
        }
        result.energy.push_back(current.value);
        if (progress) progress(iteration, current.value);
    }
    result.points = positions(points);
    return result;
}

}  // namespace ccbn
