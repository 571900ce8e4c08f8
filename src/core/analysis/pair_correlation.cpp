#include "analysis/pair_correlation.h"

#include <algorithm>
#include <cmath>

#include "spatial/point_tree.h"

namespace ccbn {

PairCorrelation pair_correlation(const std::vector<Vec3>& points, const std::vector<double>& spacing,
                                 const PairCorrelationParams& p) {
    PairCorrelation g;
    const int n = static_cast<int>(points.size());
    const double step = p.max_radius / p.samples;
    for (int k = 0; k < p.samples; ++k) g.radius.push_back((k + 0.5) * step);
    g.value.assign(p.samples, 0.0);
    if (n < 2) return g;
    const double pi = 3.14159265358979323846, rho_u = 2 / std::sqrt(3.0);
    const double reach = p.max_radius + 4 * p.sigma;  // the kernel's support, in spacings
    const double max_spacing = *std::max_element(spacing.begin(), spacing.end());
    const PointTree tree(points);
    const double norm = 1 / (p.sigma * std::sqrt(2 * pi));
    for (int i = 0; i < n; ++i)
        for (const auto& [j, squared] : tree.within(points[i], reach * max_spacing)) {
            if (j == i) continue;
            const double d = std::sqrt(squared) / spacing[i];
            if (d >= reach) continue;
            const int first = std::max(0, int((d - 4 * p.sigma) / step)), last = std::min(p.samples - 1, int((d + 4 * p.sigma) / step));
            for (int k = first; k <= last; ++k) {
                const double u = (g.radius[k] - d) / p.sigma;
                g.value[k] += norm * std::exp(-0.5 * u * u);
            }
        }
    for (int k = 0; k < p.samples; ++k) g.value[k] /= (n - 1) * rho_u * 2 * pi * g.radius[k];
    return g;
}

}  // namespace ccbn
