#include "analysis/spacing_statistics.h"

#include <algorithm>
#include <cmath>

#include "spatial/point_tree.h"

namespace ccbn {

double hexagonal_spacing(double area, int n) { return std::sqrt(2 * area / (std::sqrt(3.0) * n)); }

SpacingStatistics spacing_statistics(const std::vector<Vec3>& points, double area) {
    SpacingStatistics stats;
    const int n = static_cast<int>(points.size());
    if (n < 2) return stats;
    stats.hexagonal_spacing = hexagonal_spacing(area, n);
    PointTree tree(points);
    double min = INFINITY, sum = 0;
    for (int i = 0; i < n; ++i) {
        double d = tree.nearest_other_distance(i);
        min = std::min(min, d);
        sum += d;
    }
    stats.min_relative = min / stats.hexagonal_spacing;
    stats.mean_relative = sum / n / stats.hexagonal_spacing;
    return stats;
}

}  // namespace ccbn
