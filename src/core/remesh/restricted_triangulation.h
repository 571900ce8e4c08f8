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
//
// Where the surface is thinner than the cells (an ear, a fin) or nearly
// touches itself, a cell reaches across to the other side and falls into
// pieces that do not touch. Only the piece that holds the point itself (its
// main component) stands for it: a meeting point on any other piece of a
// cell gives no triangle, and remesh_repair.h closes the hole left there.
#include <vector>

#include "features/feature_curves.h"

namespace ccbn {

struct DualTriangle {
    Triangle corners;  ///< turning the way most of its meeting points do
    int votes;         ///< the cells that saw it: 3 per meeting point
    bool agreed;       ///< every meeting point turns the same way
};

struct RestrictedTriangulation {
    std::vector<DualTriangle> triangles;  ///< in increasing order of their sorted corners
    std::vector<double> capacity;         ///< of each point's cell
    int meeting_points = 0;  ///< diagram vertices where three cells meet, over all cells
    int outvoted = 0;        ///< triples seen from one cell only, dropped
    int cells_in_pieces = 0;  ///< cells with more than one connected component
    int off_main = 0;         ///< triples met on a cell's other component, dropped
    int split_orientation = 0;  ///< triangles that are not `agreed`
};

/// \pre points.size() == weights.size() >= 1, all finite; the mesh validated.
/// `features`: curves no cell reaches across (facing_power_diagram.h).
RestrictedTriangulation restricted_triangulation(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                                 const std::vector<double>& weights, const FeatureCurves& features = {});

}  // namespace ccbn
