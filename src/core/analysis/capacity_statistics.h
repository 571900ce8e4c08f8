#pragma once
// How far the cells are from their target capacities (the paper's Fig. 13).
#include <vector>

namespace ccbn {

struct CapacityStatistics {
    double total = 0;            ///< the mass the targets share
    double relative_std = 0;     ///< (1/m) sqrt(mean((m_i - m)^2)), m = total / n
    double max_relative_error = 0;  ///< max |m_i - m| / m
    int empty_cells = 0;
};

/// Uniform targets m = total_mass / n (total_mass: the mesh's density integral).
CapacityStatistics capacity_statistics(const std::vector<double>& capacity, double total_mass);
/// Per-cell targets (multi-capacity): the std of m_i - t_i over the mean
/// target, and the largest |m_i - t_i| / t_i.
CapacityStatistics capacity_statistics(const std::vector<double>& capacity, const std::vector<double>& targets);

}  // namespace ccbn
