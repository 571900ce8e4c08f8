#pragma once
// Which points lie on which mesh edges (the sampler puts the points of a
// feature curve or a boundary exactly on its edges), and in what order
// along each feature curve: what tells a remesh's boundary loops from its
// holes, and whether its edges follow the features.
#include <array>
#include <vector>

#include "features/feature_curves.h"

namespace ccbn {

struct EdgePoint {
    int edge = -1;        ///< index into the given edges, -1: on none
    double along = 0;     ///< 0 at the edge's first vertex, 1 at its second
};

/// Per point, an edge it lies on (within 1e-9 of the mesh's diagonal).
std::vector<EdgePoint> points_on_edges(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                       const std::vector<std::array<int, 2>>& edges);

/// Per curve, the points on it in order from its first vertex to its last.
std::vector<std::vector<int>> points_along_curves(const SurfaceMesh& mesh, const FeatureCurves& curves,
                                                  const std::vector<Vec3>& points);

/// The mesh's boundary edges (those of one triangle).
std::vector<std::array<int, 2>> boundary_edges(const SurfaceMesh& mesh);

}  // namespace ccbn
