#pragma once
// The two-sided Hausdorff distance between two triangle meshes: the largest
// distance from a point of either surface to the other one (CGAL's bounded
// error algorithm, so the value is within `error_bound` of the true one;
// sequential: its parallel path needs METIS beside TBB).
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct HausdorffDistance {
    double a_to_b = 0;  ///< largest distance from a point of a to b
    double b_to_a = 0;
    double two_sided() const { return a_to_b > b_to_a ? a_to_b : b_to_a; }
};

/// \pre both meshes have a triangle; `error_bound` > 0.
HausdorffDistance hausdorff_distance(const std::vector<Vec3>& a_positions, const std::vector<Triangle>& a_triangles,
                                     const std::vector<Vec3>& b_positions, const std::vector<Triangle>& b_triangles,
                                     double error_bound);

}  // namespace ccbn
