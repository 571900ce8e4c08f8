#include "rpd/clip_polygon.h"

namespace ccbn {

void ClipPolygon::assign_triangle(const SurfaceMesh& mesh, const std::vector<Vec3>& positions, int t) {
    reserve(3);
    for (int k = 0; k < 3; ++k) {
        const int v = mesh.triangles[t][k];
        set(k, positions[v], mesh.density[v], kTriangleSide);
    }
    count = 3;
}

bool clip_by_bisector(const ClipPolygon& in, const Vec3& xs, double ws, const Vec3& xj, double wj, int j,
                      ClipPolygon& out) {
    const Vec3 e = xj - xs;
    const double offset = e.squaredNorm() + ws - wj;
    const int n = in.count;
    const Vec3* points = in.points.data();
    double side_small[32];
    std::vector<double> side_large;
    double* side = side_small;
    if (n > 32) {
        side_large.resize(n);
        side = side_large.data();
    }
    bool any_outside = false;
    for (int k = 0; k < n; ++k) {
        side[k] = 2.0 * (points[k] - xs).dot(e) - offset;
        any_outside |= side[k] > 0;
    }
    if (!any_outside) return false;

    // A convex polygon gains at most one vertex per cut; rounding can make a
    // nearly degenerate one cross the line more often, never more than 2n.
    // Raw pointers, so that the compiler need not reload the vectors' data
    // after every store (this loop is a third of a diagram's clipping).
    out.reserve(2 * n);
    const double* density = in.density.data();
    const int* label = in.edge_label.data();
    Vec3* out_points = out.points.data();
    double* out_density = out.density.data();
    int* out_label = out.edge_label.data();
    int m = 0;
    for (int k = 0; k < n; ++k) {
        const int next = k + 1 == n ? 0 : k + 1;
        const bool inside = side[k] <= 0, next_inside = side[next] <= 0;
        if (inside) {
            out_points[m] = points[k];
            out_density[m] = density[k];
            out_label[m++] = label[k];
        }
        if (inside != next_inside) {
            const double u = side[k] / (side[k] - side[next]);
            out_points[m] = points[k] + u * (points[next] - points[k]);
            out_density[m] = density[k] + u * (density[next] - density[k]);
            // Leaving the half-space starts a bisector edge; entering resumes edge k.
            out_label[m++] = inside ? j : label[k];
        }
    }
    out.count = m;
    return true;
}

}  // namespace ccbn
