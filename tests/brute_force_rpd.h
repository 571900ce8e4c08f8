#pragma once
// The reference the engine is checked against: every triangle clipped by
// every pair of sites, O(triangles * n^2), with its own tiny clipper so a bug
// in the engine's clipping cannot hide in both.
#include <Eigen/Geometry>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn::test {

struct ReferenceCells {
    std::vector<double> capacity;
    std::vector<Vec3> first_moment;
    std::vector<double> energy;  ///< integral of rho |x - x_i|^2, by a cubic-exact quadrature
};

/// Strang-Fix 4-point rule, exact for cubic polynomials on a triangle.
template <class F>
double cubic_quadrature(const Vec3& a, const Vec3& b, const Vec3& c, double ra, double rb, double rc, F f) {
    double area = 0.5 * (b - a).cross(c - a).norm();
    auto at = [&](double l0, double l1, double l2) { return (l0 * ra + l1 * rb + l2 * rc) * f(l0 * a + l1 * b + l2 * c); };
    double sum = -27.0 / 48 * at(1.0 / 3, 1.0 / 3, 1.0 / 3) +
                 25.0 / 48 * (at(0.6, 0.2, 0.2) + at(0.2, 0.6, 0.2) + at(0.2, 0.2, 0.6));
    return area * sum;
}

inline ReferenceCells brute_force_cells(const SurfaceMesh& mesh, const std::vector<Vec3>& x,
                                        const std::vector<double>& w) {
    const int n = static_cast<int>(x.size());
    ReferenceCells ref{std::vector<double>(n, 0.0), std::vector<Vec3>(n, Vec3::Zero()), std::vector<double>(n, 0.0)};
    struct V {
        Vec3 p;
        double rho;
    };
    for (int t = 0; t < mesh.triangle_count(); ++t)
        for (int i = 0; i < n; ++i) {
            std::vector<V> poly;
            for (int k = 0; k < 3; ++k) poly.push_back({mesh.corner(t, k), mesh.density[mesh.triangles[t][k]]});
            for (int j = 0; j < n && poly.size() >= 3; ++j) {
                if (j == i) continue;
                // inside: |p - x_i|^2 - w_i <= |p - x_j|^2 - w_j
                auto f = [&](const Vec3& p) { return (p - x[i]).squaredNorm() - w[i] - (p - x[j]).squaredNorm() + w[j]; };
                std::vector<V> out;
                for (size_t k = 0; k < poly.size(); ++k) {
                    const V& a = poly[k];
                    const V& b = poly[(k + 1) % poly.size()];
                    double fa = f(a.p), fb = f(b.p);
                    if (fa <= 0) out.push_back(a);
                    if ((fa <= 0) != (fb <= 0)) {
                        double s = fa / (fa - fb);
                        out.push_back({a.p + s * (b.p - a.p), a.rho + s * (b.rho - a.rho)});
                    }
                }
                poly = out;
            }
            for (size_t k = 1; k + 1 < poly.size(); ++k) {
                const V &a = poly[0], &b = poly[k], &c = poly[k + 1];
                double area = 0.5 * (b.p - a.p).cross(c.p - a.p).norm();
                double rs = a.rho + b.rho + c.rho;
                ref.capacity[i] += area * rs / 3;
                ref.first_moment[i] += area / 12 * (a.rho * a.p + b.rho * b.p + c.rho * c.p + rs * (a.p + b.p + c.p));
                ref.energy[i] += cubic_quadrature(a.p, b.p, c.p, a.rho, b.rho, c.rho,
                                                  [&](const Vec3& q) { return (q - x[i]).squaredNorm(); });
            }
        }
    return ref;
}

}  // namespace ccbn::test
