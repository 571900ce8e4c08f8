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
    double side_small[32];
    std::vector<double> side_large;
    double* side = side_small;
    if (n > 32) {
        side_large.resize(n);
        side = side_large.data();
    }
    bool any_outside = false;
    for (int k = 0; k < n; ++k) {
        side[k] = 2.0 * (in.points[k] - xs).dot(e) - offset;
        any_outside |= side[k] > 0;
    }
    if (!any_outside) return false;

    // A convex polygon gains at most one vertex per cut; rounding can make a
    // nearly degenerate one cross the line more often, never more than 2n.
    out.reserve(2 * n);
    int m = 0;
    for (int k = 0; k < n; ++k) {
        int next = k + 1 == n ? 0 : k + 1;
        bool inside = side[k] <= 0, next_inside = side[next] <= 0;
        if (inside) out.set(m++, in.points[k], in.density[k], in.edge_label[k]);
        if (inside != next_inside) {
            double u = side[k] / (side[k] - side[next]);
            Vec3 p = in.points[k] + u * (in.points[next] - in.points[k]);
            double rho = in.density[k] + u * (in.density[next] - in.density[k]);
            // Leaving the half-space starts a bisector edge; entering resumes edge k.
            out.set(m++, p, rho, inside ? j : in.edge_label[k]);
        }
    }
    out.count = m;
    return true;
}

}  // namespace ccbn
