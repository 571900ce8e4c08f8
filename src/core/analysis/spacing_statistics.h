#pragma once
// Point spacing relative to the ideal: the nearest-neighbour distance of a
// hexagonal packing of n points on the same area, d_hex = sqrt(2 A / (sqrt(3) n)),
// or with a density each point's local spacing d_hex sqrt(rho_mean / rho).
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct SpacingStatistics {
    double hexagonal_spacing = 0;   ///< d_hex
    double min_relative = 0;        ///< min_i (nearest-neighbour distance of i) / s_i
    double mean_relative = 0;       ///< mean_i (nearest-neighbour distance of i) / s_i
};

double hexagonal_spacing(double area, int n);
/// s_i = d_hex for every point.
SpacingStatistics spacing_statistics(const std::vector<Vec3>& points, double area);
/// s_i = local_spacing[i].
SpacingStatistics spacing_statistics(const std::vector<Vec3>& points, const std::vector<double>& local_spacing,
                                     double area);

}  // namespace ccbn
