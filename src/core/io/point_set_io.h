#pragma once
// Weighted point sets on disk: PLY (vertex x, y, z and optional weight, any
// scalar type, ascii or binary) or text lines "x y z [w]".
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct PointSet {
    std::vector<Vec3> points;
    std::vector<double> weights;  ///< zeros when the file has none
    bool has_weights = false;
};

/// \throw InputError naming the file and the reason (missing, malformed,
///        empty, non-finite values).
PointSet read_point_set(const std::string& path);

}  // namespace ccbn
