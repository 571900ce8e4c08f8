#include "rpd/polygon_integrals.h"

#include <Eigen/Geometry>

namespace ccbn {
namespace {

// Integral over a triangle of rho |x - c|^2 with rho and x linear, y_a = x_a - c:
// with integral(l_a l_b l_c) = A/60 (1 + d_ab + d_bc + d_ac + 2 d_ab d_bc),
//   = A/60 sum_c rho_c (|Y|^2 + sum_a |y_a|^2 + 2 y_c.Y + 2 |y_c|^2),  Y = y_0 + y_1 + y_2.
double triangle_second_moment(const Vec3 y[3], const double rho[3], double area) {
    const Vec3 sum = y[0] + y[1] + y[2];
    const double squares[3] = {y[0].squaredNorm(), y[1].squaredNorm(), y[2].squaredNorm()};
    const double common = sum.squaredNorm() + squares[0] + squares[1] + squares[2];
    double total = 0;
    for (int c = 0; c < 3; ++c) total += rho[c] * (common + 2 * y[c].dot(sum) + 2 * squares[c]);
    return total * area / 60.0;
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

Vec3 edge_density_moment(const ClipPolygon& polygon, int k) {
    int next = k + 1 == polygon.size() ? 0 : k + 1;
    const Vec3 &a = polygon.points[k], &b = polygon.points[next];
    const double ra = polygon.density[k], rb = polygon.density[next];
    return (b - a).norm() * ((2 * ra + rb) * a + (ra + 2 * rb) * b) / 6.0;
}

double polygon_area(const Vec3* points, int count) {
    Vec3 twice = Vec3::Zero();
    for (int k = 1; k + 1 < count; ++k) twice += (points[k] - points[0]).cross(points[k + 1] - points[0]);
    return 0.5 * twice.norm();
}

}  // namespace ccbn
