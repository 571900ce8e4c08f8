#pragma once
// The restricted regular triangulation (RRT): the dual of the restricted
// power diagram. Three points form a triangle where their cells meet at one
// point of the surface (a vertex of the diagram inside a mesh triangle), and
// the triangle turns the way the mesh triangle there does.
//
// Each meeting point is seen from its three cells. Where four cells nearly
// meet, rounding can make the cells disagree on which two of them touch; a
// triangle is kept when at least two of its three cells see it, which picks
// one diagonal of the four.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct RestrictedTriangulation {
    std::vector<Vec3> positions;     ///< vertex i is point i
    std::vector<Triangle> triangles;
    int meeting_points = 0;  ///< diagram vertices where three cells meet, over all cells
    int outvoted = 0;        ///< triples seen from one cell only, dropped
    int split_orientation = 0;  ///< triangles whose meeting points disagree on the turn
};

/// \pre points.size() == weights.size() >= 1, all finite; the mesh validated.
RestrictedTriangulation restricted_triangulation(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                                 const std::vector<double>& weights);

}  // namespace ccbn
