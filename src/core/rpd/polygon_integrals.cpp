#include "rpd/polygon_integrals.h"

#include <Eigen/Geometry>

namespace ccbn {
namespace {

// Integral over a triangle of rho |x - c|^2 with rho and x linear:
// sum over corner triples (a, b, c) of rho_c (y_a . y_b) * integral(l_a l_b l_c),
// where integral(l_a l_b l_c) = area/10, area/30 or area/60 for 3, 2 or 1
// distinct... repeated indices (2 A n_a! n_b! n_c! / 5!).
double triangle_second_moment(const Vec3 y[3], const double rho[3], double area) {
    double gram[3][3];
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) gram[a][b] = y[a].dot(y[b]);
    double sum = 0;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 3; ++c) {
                int equal_pairs = (a == b) + (b == c) + (a == c);
                double weight = equal_pairs == 3 ? 6.0 : (equal_pairs == 1 ? 2.0 : 1.0);
                sum += rho[c] * gram[a][b] * weight;
            }
    return sum * area / 60.0;
}

}  // namespace

PolygonIntegrals integrate_polygon(const ClipPolygon& polygon, const Vec3& center) {
    PolygonIntegrals out;
    const int n = polygon.size();
    for (int k = 1; k + 1 < n; ++k) {
        const Vec3* p[3] = {&polygon.points[0], &polygon.points[k], &polygon.points[k + 1]};
        const double rho[3] = {polygon.density[0], polygon.density[k], polygon.density[k + 1]};
        double area = 0.5 * (*p[1] - *p[0]).cross(*p[2] - *p[0]).norm();
        double rho_sum = rho[0] + rho[1] + rho[2];
        out.area += area;
        out.mass += area * rho_sum / 3.0;
        // integral(l_a l_b) = A/12 (1 + delta_ab)  =>  A/12 (sum rho_a x_a + sum rho * sum x)
        out.first_moment += area / 12.0 * (rho[0] * *p[0] + rho[1] * *p[1] + rho[2] * *p[2] +
                                            rho_sum * (*p[0] + *p[1] + *p[2]));
        const Vec3 y[3] = {*p[0] - center, *p[1] - center, *p[2] - center};
        out.second_moment += triangle_second_moment(y, rho, area);
    }
    return out;
}

double edge_density_integral(const ClipPolygon& polygon, int k) {
    int next = k + 1 == polygon.size() ? 0 : k + 1;
    double length = (polygon.points[next] - polygon.points[k]).norm();
    return length * 0.5 * (polygon.density[k] + polygon.density[next]);
}

}  // namespace ccbn
