#pragma once
// Where the points whose cells the feature curves cut should go: the
// weighted barycentre of their stretch of curve (a Lloyd step along the
// curve), projected back onto it; corners pull their owner onto themselves.
//
// The stretches come from the power diagram restricted to each curve edge:
// along an edge a + t (b - a) the power distances of the sites differ by
// functions linear in t, so the owners are the lower envelope of lines.
// The candidates of an edge are the sites with a cell piece in a triangle
// holding the edge (complete: a cell meeting the edge meets the triangle).
#include <vector>

#include "features/feature_curves.h"
#include "rpd/restricted_power_diagram.h"

namespace ccbn {

struct FeatureTargets {
    std::vector<char> on_feature;  ///< per site: its cell is cut by a curve (or owns a corner)
    std::vector<Vec3> target;      ///< the position on the curve, where on_feature
    int corner_points = 0;
};

/// A cell is taken as cut when its stretch of curve is at least `min_stretch`
/// times its size (sqrt(capacity / rho)); corners always pull their owner.
/// \pre rpd computed with keep_geometry (its pieces name the sites per triangle).
FeatureTargets feature_targets(const SurfaceMesh& mesh, const FeatureCurves& curves,
                               const RestrictedPowerDiagram& rpd, const std::vector<Vec3>& sites,
                               const std::vector<double>& weights, double min_stretch = 0.5);

/// The closest point to p on curve c.
Vec3 closest_on_curve(const SurfaceMesh& mesh, const FeatureCurve& curve, const Vec3& p);

/// Along each curve, the largest gap between consecutive points lying on it
/// (within `tolerance`), curve ends and corners included, over `spacing`.
double largest_feature_gap(const SurfaceMesh& mesh, const FeatureCurves& curves, const std::vector<Vec3>& points,
                           double spacing, double tolerance = 1e-9);

}  // namespace ccbn
