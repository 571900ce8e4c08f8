#pragma once
// Makes the restricted regular triangulation a manifold where the cells do
// not give one: on parts of the surface thinner than the cells (three cells
// meeting on both sides of a sheet), and where rounding split a point where
// four cells meet. In four steps, each logged with where it happened:
//  1. triangles are taken most trusted first (agreed on their turn, then by
//     votes); one that would give an edge a third triangle, or a second
//     one running the same way along it, is left out;
//  2. where a vertex's triangles form more than one fan, all but the largest
//     fan are left out;
//  3. holes (boundary loops with a vertex that is not on the input's
//     boundary) are closed by ears, the best-shaped first;
//  4. a vertex left on no triangle is put into the nearest triangle;
//  5. the triangles these made are improved by edge flips (the smallest
//     angle up, no fold, no edge along a curve).
#include <string>
#include <vector>

#include "remesh/restricted_triangulation.h"

namespace ccbn {

struct RemeshRepair {
    std::string what;
    Vec3 where;
    bool serious = true;  ///< all but closing a small hole (RemeshRepairs::serious)
};

struct RemeshRepairs {
    int left_out = 0;           ///< step 1
    int fan_triangles = 0;      ///< step 2
    int holes_closed = 0;       ///< step 3
    int hole_triangles = 0;
    int holes_left_open = 0;    ///< no ear could close them
    int large_holes = 0;        ///< closed holes of more than four edges
    int vertices_inserted = 0;  ///< step 4
    int flips = 0;              ///< step 5
    std::vector<RemeshRepair> log;  ///< one entry per repair
    int total() const { return left_out + fan_triangles + holes_closed + holes_left_open + vertices_inserted; }
    /// Repairs beyond closing a small hole (where a curve's points meet, or
    /// four cells meet at one point): the signs of a part too thin for the points.
    int serious() const { return left_out + fan_triangles + large_holes + holes_left_open + vertices_inserted; }
};

/// `on_boundary[i]`: point i lies on the input's boundary (its loops are
/// kept open); `on_curve[i]`: on a feature curve or the boundary (an edge
/// between two such points is never flipped). Both empty or one per point.
std::vector<Triangle> repaired_triangulation(const std::vector<Vec3>& positions,
                                             const std::vector<DualTriangle>& dual,
                                             const std::vector<char>& on_boundary, const std::vector<char>& on_curve,
                                             RemeshRepairs& repairs);

}  // namespace ccbn
