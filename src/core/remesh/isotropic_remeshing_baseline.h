#pragma once
// The remesher users compare with: CGAL's isotropic remeshing (Botsch and
// Kobbelt's split, collapse, flip and smooth), with the target edge length
// searched so that it ends with about the vertex count asked for. Feature
// curves and boundary edges are constraints: split and collapsed along
// themselves, never crossed.
#include <vector>

#include "features/feature_curves.h"

namespace ccbn {

struct IsotropicRemesh {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;
    double edge_length = 0;  ///< the target length of the run kept
    int runs = 0;            ///< remeshings tried in the search
};

/// Up to 5 runs of 5 iterations each; keeps the run whose vertex count is
/// nearest `vertices` (stops early within 1%).
IsotropicRemesh cgal_isotropic_remeshing(const SurfaceMesh& mesh, int vertices, const FeatureCurves& features);

}  // namespace ccbn
