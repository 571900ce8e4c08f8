#pragma once
// The power diagram of the points on the surface, where each triangle is
// shared only among the points that face its way: the combinatorics the
// remesh takes its triangles from.
//
// The restricted power diagram (rpd/) cuts the surface by 3D power cells,
// so on a part thinner than the cells (a camel's tail, an ear, two sheets
// that nearly touch) a point's cell reaches through to the other side, and
// its dual is not a manifold there. Here a point may own part of a triangle
// only when one of the triangles it lies on faces within `max_turn` of it:
// the two sides of a sheet are cut apart, while a sharp feature (up to
// `max_turn` between its faces) still joins the faces along it. Where the
// surface does not bend that much within a cell, both diagrams are one.
//
// Feature curves cut the surface into patches the same way: a point owns
// part of a triangle only in a patch it lies in (a point on a curve lies in
// the patches on both sides), so no cell reaches across a curve, and the
// curve's points alone meet along it.
#include <vector>

#include "features/feature_curves.h"
#include "rpd/restricted_power_diagram.h"

namespace ccbn {

/// Only `pieces`, `piece_points` and `piece_edge_labels` are filled, in
/// triangle order. \pre points.size() == weights.size() >= 1, all finite.
RestrictedPowerDiagram facing_power_diagram(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                            const std::vector<double>& weights, const FeatureCurves& features = {},
                                            double max_turn_degrees = 135);

}  // namespace ccbn
