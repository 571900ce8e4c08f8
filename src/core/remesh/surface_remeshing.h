#pragma once
// `ccbn remesh`: a sample's restricted regular triangulation as a mesh, with
// the measures of how good it is (remesh_measures.h).
#include <vector>

#include "features/feature_curves.h"
#include "remesh/remesh_measures.h"

namespace ccbn {

struct Remesh {
    std::vector<Vec3> positions;  ///< vertex i is point i
    std::vector<Triangle> triangles;
    int outvoted = 0;           ///< meeting points seen from one cell only (dropped)
    int split_orientation = 0;  ///< triangles whose meeting points disagreed on the turn
    RemeshMeasures measures;
};

/// `targets`: the points' target capacities (empty: equal).
/// \pre points and weights finite, of one size >= 1; the mesh validated.
Remesh remesh_from_points(const SurfaceMesh& mesh, const std::vector<Vec3>& points, const std::vector<double>& weights,
                          const std::vector<double>& targets);

}  // namespace ccbn
