#include "sampling/sample_elimination.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "sampling/random_surface_points.h"
#include "spatial/point_tree.h"

namespace ccbn {
namespace {

struct Neighbour {
    int index;
    double weight;
};

/// For every candidate, its neighbours and the weights they exchange.
std::vector<std::vector<Neighbour>> neighbour_weights(const std::vector<Vec3>& points,
                                                      const std::vector<double>& scale, double r_max,
                                                      double r_min, double alpha) {
    const double max_scale = *std::max_element(scale.begin(), scale.end());
    PointTree tree(points);
    std::vector<std::vector<Neighbour>> neighbours(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        for (const auto& [j, squared] : tree.within(points[i], 2 * r_max * max_scale)) {
            if (j == static_cast<int>(i)) continue;
            const double s = 0.5 * (scale[i] + scale[j]);
            const double d = std::max(std::sqrt(squared), 2 * r_min * s);
            if (d >= 2 * r_max * s) continue;
            neighbours[i].push_back({j, std::pow(1 - d / (2 * r_max * s), alpha)});
        }
    }
    return neighbours;
}

}  // namespace

std::vector<Vec3> poisson_disk_points(const SurfaceMesh& mesh, int n, std::uint64_t seed,
                                      const SampleEliminationParams& params) {
    const int m = std::max(n, static_cast<int>(std::ceil(params.candidate_factor * n)));
    std::vector<SurfaceSample> candidates = random_surface_samples(mesh, m, seed);
    std::vector<Vec3> points;
    std::vector<double> scale;  // local spacing relative to the mean: (rho_mean / rho)^(1/2)
    const double area = surface_area(mesh), rho_mean = density_integral(mesh) / area;
    for (const SurfaceSample& c : candidates) {
        points.push_back(c.position);
        scale.push_back(std::sqrt(rho_mean / c.density));
    }
    // Yuksel's r_max: the disk radius of the densest packing of n points (2D).
    const double r_max = std::sqrt(area / (2 * std::sqrt(3.0) * n));
    const double r_min = r_max * (1 - std::pow(static_cast<double>(n) / m, params.gamma)) * params.beta;
    auto neighbours = neighbour_weights(points, scale, r_max, r_min, params.alpha);

    std::vector<double> weight(m, 0.0);
    for (int i = 0; i < m; ++i)
        for (const Neighbour& nb : neighbours[i]) weight[i] += nb.weight;
    // A max-heap with lazy deletion: stale entries (weight changed) are skipped.
    std::priority_queue<std::pair<double, int>> heap;
    for (int i = 0; i < m; ++i) heap.push({weight[i], i});
    std::vector<char> removed(m, 0);
    for (int left = m; left > n;) {
        auto [w, i] = heap.top();
        heap.pop();
        if (removed[i] || w != weight[i]) continue;
        removed[i] = 1;
        --left;
        for (const Neighbour& nb : neighbours[i]) {
            if (removed[nb.index]) continue;
            weight[nb.index] -= nb.weight;
            heap.push({weight[nb.index], nb.index});
        }
    }
    std::vector<Vec3> kept;
    kept.reserve(n);
    for (int i = 0; i < m; ++i)
        if (!removed[i]) kept.push_back(points[i]);
    return kept;
}

}  // namespace ccbn
