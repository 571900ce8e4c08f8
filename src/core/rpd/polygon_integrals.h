#pragma once
// Exact integrals of a linear density over a planar convex polygon (fanned
// into triangles): mass, first moment and the second moment about a point.
#include "rpd/clip_polygon.h"

namespace ccbn {

struct PolygonIntegrals {
    double area = 0;
    double mass = 0;              ///< integral of rho
    Vec3 first_moment = Vec3::Zero();  ///< integral of rho x
    double second_moment = 0;     ///< integral of rho |x - center|^2
};

PolygonIntegrals integrate_polygon(const ClipPolygon& polygon, const Vec3& center);

/// Area of the planar convex polygon points[0 .. count) (fanned from its first vertex).
double polygon_area(const Vec3* points, int count);

/// Integral of rho along the polygon's edge k (linear rho): length * mean.
double edge_density_integral(const ClipPolygon& polygon, int k);
/// Integral of rho x along the polygon's edge k (exact: rho and x are linear).
Vec3 edge_density_moment(const ClipPolygon& polygon, int k);

}  // namespace ccbn
