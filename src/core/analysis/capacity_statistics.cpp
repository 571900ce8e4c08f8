#include "analysis/capacity_statistics.h"

#include <algorithm>
#include <cmath>

namespace ccbn {

CapacityStatistics capacity_statistics(const std::vector<double>& capacity, double total_mass) {
    return capacity_statistics(capacity, std::vector<double>(capacity.size(), total_mass / capacity.size()));
}

CapacityStatistics capacity_statistics(const std::vector<double>& capacity, const std::vector<double>& targets) {
    CapacityStatistics stats;
    if (capacity.empty()) return stats;
    double squares = 0;
    for (size_t i = 0; i < capacity.size(); ++i) {
        const double diff = capacity[i] - targets[i];
        stats.total += targets[i];
        squares += diff * diff;
        stats.max_relative_error = std::max(stats.max_relative_error, std::abs(diff) / targets[i]);
        if (capacity[i] <= 0) ++stats.empty_cells;
    }
    stats.relative_std = std::sqrt(squares / capacity.size()) / (stats.total / capacity.size());
    return stats;
}

}  // namespace ccbn
