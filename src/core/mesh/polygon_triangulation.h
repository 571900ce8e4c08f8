#pragma once
// Polygonal faces as triangles. A fan is only right for convex faces: a
// non-convex one (an L, a dart) gets triangles outside it and too much
// area, so polygons are cut by ear clipping in their own plane.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

/// Appends count - 2 triangles covering the polygon corners[0 .. count)
/// (indices into `positions`), oriented like the polygon. The polygon is
/// projected onto its plane (the Newell normal); a polygon whose corners are
/// all on one line gives a fan of zero-area triangles.
/// \return false if the polygon crosses itself in its plane (no triangulation).
bool triangulate_polygon(const std::vector<Vec3>& positions, const int* corners, int count,
                         std::vector<Triangle>& out);

}  // namespace ccbn
