#include "analysis/capacity_statistics.h"

#include <algorithm>
#include <cmath>

namespace ccbn {

CapacityStatistics capacity_statistics(const std::vector<double>& capacity, double total_mass) {
    CapacityStatistics stats;
    stats.total = total_mass;
    if (capacity.empty()) return stats;
    const double mean = stats.total / capacity.size();
    double squares = 0;
    for (double m : capacity) {
        squares += (m - mean) * (m - mean);
        stats.max_relative_error = std::max(stats.max_relative_error, std::abs(m - mean) / mean);
        if (m <= 0) ++stats.empty_cells;
    }
    stats.relative_std = std::sqrt(squares / capacity.size()) / mean;
    return stats;
}

}  // namespace ccbn
