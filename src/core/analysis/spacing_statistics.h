#pragma once
// Point spacing relative to the ideal: the nearest-neighbour distance of a
// hexagonal packing of n points on the same area, d_hex = sqrt(2 A / (sqrt(3) n)).
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct SpacingStatistics {
    double hexagonal_spacing = 0;   ///< d_hex
    double min_relative = 0;        ///< min_i (nearest-neighbour distance of i) / d_hex
    double mean_relative = 0;       ///< mean_i (nearest-neighbour distance of i) / d_hex
};

double hexagonal_spacing(double area, int n);
SpacingStatistics spacing_statistics(const std::vector<Vec3>& points, double area);

}  // namespace ccbn
