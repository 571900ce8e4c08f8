#pragma once
// The largest value over a triangle of the lower envelope of its corner
// owners' powers: max over x in T of min_o pow_o(x). No site owns a point of
// T where its power exceeds this, so it bounds the sites worth clipping by.
//
// Each owner's region of T (where its power is the least of the owners') is
// a convex polygon, and pow_o is convex, so the maximum is at a vertex of a
// region: a corner, a point where an edge crosses a bisector, or the point
// where the three owners tie. This is tighter than min_o max_corner pow_o,
// which for a corner's owner counts the far corners it does not own; with
// fewer candidates, a diagram of 200K random sites on bunny00 took 4.9%
// fewer instructions (callgrind, one thread).
#include "mesh/surface_mesh.h"

namespace ccbn {

/// corners[k] is owned by the site at owner_x[k] with weight owner_w[k]
/// (owners may repeat). The result is rounded up by 1e-9 of the squared
/// sizes involved (edges, owners' distances, the result itself), so that
/// it stays an upper bound.
double owner_envelope_maximum(const Vec3 corners[3], const Vec3 owner_x[3], const double owner_w[3]);

}  // namespace ccbn
