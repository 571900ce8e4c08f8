// The randomness improvement of CapacityOptimizer (paper Section 4.4, step 12
// of Algorithm 1): after convergence the cells form hexagonal patches. Each
// point is measured for regularity (valence 6 in the restricted regular
// triangulation and evenly spaced neighbours); regular points and their
// one-ring get Gaussian noise in their tangent plane, scaled by their mean
// neighbour distance, and are projected back onto the surface (so they move
// within and across triangles). The optimizer then runs its loop again.

#include <algorithm>
#include <cmath>
#include <random>

#include "optimize/capacity_optimizer.h"

namespace ccbn {
namespace {

/// Neighbour lists of the restricted regular triangulation.
std::vector<std::vector<int>> neighbour_lists(const RestrictedPowerDiagram& rpd) {
    std::vector<std::vector<int>> lists(rpd.site_count());
    for (const NeighbourPair& p : rpd.neighbours) {
        lists[p.i].push_back(p.j);
        lists[p.j].push_back(p.i);
    }
    return lists;
}

/// A standard normal from the raw engine (Box-Muller), independent of the
/// standard library's distributions, so a seed gives the same points everywhere.
double standard_normal(std::mt19937_64& engine) {
    const double u1 = ((engine() >> 11) + 1) * 0x1.0p-53, u2 = (engine() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * 3.14159265358979323846 * u2);
}

}  // namespace

void CapacityOptimizer::randomize_regular_points() {
    auto stays_on_curve = [&](int i) { return !on_feature_.empty() && on_feature_[i]; };
    const std::vector<std::vector<int>> neighbours = neighbour_lists(rpd_);
    const int n = setup_.n;
    std::vector<double> mean_distance(n, 0.0);
    std::vector<char> perturb(n, 0);
    for (int i = 0; i < n; ++i) {
        if (neighbours[i].empty()) continue;
        double sum = 0, squares = 0;
        for (int j : neighbours[i]) {
            const double d = (points_[j] - points_[i]).norm();
            sum += d, squares += d * d;
        }
        const double k = static_cast<double>(neighbours[i].size()), mean = sum / k;
        const double spread = std::sqrt(std::max(0.0, squares / k - mean * mean)) / mean;
        mean_distance[i] = mean;
        if (neighbours[i].size() == 6 && spread <= setup_.params.regularity_spread && !stays_on_curve(i)) {
            perturb[i] = 1;
            for (int j : neighbours[i]) perturb[j] = 1;
        }
    }
    state_.valence_before_noise = rpd_.valence;
    std::mt19937_64 engine(setup_.seed * 0x9E3779B97F4A7C15ull + 1 + state_.randomize_rounds);
    std::vector<Vec3> proposed = points_;
    int moved = 0;
    for (int i = 0; i < n; ++i) {
        if (!perturb[i] || stays_on_curve(i)) continue;  // feature points stay on their curves
        const Vec3 normal = triangle_normal(mesh_, point_triangle_[i]);
        Vec3 offset(standard_normal(engine), standard_normal(engine), standard_normal(engine));
        offset -= offset.dot(normal) * normal;
        proposed[i] += setup_.params.noise_sigma * mean_distance[i] * offset;
        ++moved;
    }
    move_points(proposed);
    // The loop restarts from zero weights (Algorithm 1, line 6); with the old
    // ones a moved point's cell could be hidden in the meantime.
    std::fill(weights_.begin(), weights_.end(), 0.0);
    update_diagram();
    state_.noise_perturbed_points = moved;
    ++state_.randomize_rounds;
}

}  // namespace ccbn
