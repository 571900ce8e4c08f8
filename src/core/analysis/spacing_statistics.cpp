#include "analysis/spacing_statistics.h"

#include <algorithm>
#include <cmath>

#include "spatial/point_tree.h"

namespace ccbn {

double hexagonal_spacing(double area, int n) { return std::sqrt(2 * area / (std::sqrt(3.0) * n)); }

SpacingStatistics spacing_statistics(const std::vector<Vec3>& points, double area) {
    return spacing_statistics(points, std::vector<double>(points.size(), hexagonal_spacing(area, int(points.size()))),
                              area);
}

SpacingStatistics spacing_statistics(const std::vector<Vec3>& points, const std::vector<double>& local_spacing,
                                     double area) {
    SpacingStatistics stats;
    const int n = static_cast<int>(points.size());
    if (n < 2) return stats;
    stats.hexagonal_spacing = hexagonal_spacing(area, n);
    PointTree tree(points);
    double min = INFINITY, sum = 0;
    for (int i = 0; i < n; ++i) {
        const double d = tree.nearest_other_distance(i) / local_spacing[i];
        min = std::min(min, d);
        sum += d;
    }
    stats.min_relative = min;
    stats.mean_relative = sum / n;
    return stats;
}

}  // namespace ccbn
