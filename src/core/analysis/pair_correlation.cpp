#include "analysis/pair_correlation.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "analysis/dda_spectrum.h"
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
    // The pair distances in a fine histogram (an eighth of the kernel's
    // width), then smoothed once: a pair costs a bin, not a kernel sum. Fixed
    // blocks of points, summed in order: the same bits for any thread count.
    const double fine = p.sigma / 8;
    const int bins = static_cast<int>(std::ceil(reach / fine));
    constexpr int kBlock = 2048;
    const int stride = base_stride(n), bases = (n + stride - 1) / stride;
    const int blocks = (bases + kBlock - 1) / kBlock;
    std::vector<std::vector<double>> counts(blocks);
    const PointTree tree(points);
    tbb::parallel_for(0, blocks, [&](int b) {
        std::vector<double>& count = counts[b];
        count.assign(bins, 0.0);
        std::vector<std::pair<int, double>> near;
        for (int k = b * kBlock; k < std::min(bases, (b + 1) * kBlock); ++k) {
            const int i = k * stride;
            tree.within_unsorted(points[i], reach * max_spacing, near);
            for (const auto& [j, squared] : near) {
                if (j == i) continue;
                const double d = std::sqrt(squared) / spacing[i];
                if (d < reach) count[std::min(bins - 1, static_cast<int>(d / fine))] += 1;
            }
        }
    });
    std::vector<double> count(bins, 0.0);
    for (const std::vector<double>& c : counts)
        for (int k = 0; k < bins; ++k) count[k] += c[k];
    const double norm = 1 / (p.sigma * std::sqrt(2 * pi));
    for (int k = 0; k < p.samples; ++k) {
        const int first = std::max(0, static_cast<int>((g.radius[k] - 4 * p.sigma) / fine));
        const int last = std::min(bins - 1, static_cast<int>((g.radius[k] + 4 * p.sigma) / fine));
        double sum = 0;
        for (int b = first; b <= last; ++b) {
            if (count[b] == 0) continue;
            const double u = (g.radius[k] - (b + 0.5) * fine) / p.sigma;
            sum += count[b] * norm * std::exp(-0.5 * u * u);
        }
        g.value[k] = sum * n / bases / ((n - 1) * rho_u * 2 * pi * g.radius[k]);
    }
    return g;
}

}  // namespace ccbn
