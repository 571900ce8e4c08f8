#include "sampling/surface_location.h"

#include <Eigen/Geometry>

namespace ccbn {

Vec3 barycentric_coordinates(const SurfaceMesh& mesh, int t, const Vec3& p) {
    const Vec3 &a = mesh.corner(t, 0), &b = mesh.corner(t, 1), &c = mesh.corner(t, 2);
    // Least squares in the triangle's plane (Ericson, Real-Time Collision Detection 3.4).
    const Vec3 e1 = b - a, e2 = c - a, d = p - a;
    const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2);
    const double denominator = d11 * d22 - d12 * d12;
    if (!(denominator > 0)) return Vec3(1, 0, 0);
    const double l1 = (d22 * d.dot(e1) - d12 * d.dot(e2)) / denominator;
    const double l2 = (d11 * d.dot(e2) - d12 * d.dot(e1)) / denominator;
    return Vec3(1 - l1 - l2, l1, l2);
}

std::vector<Vec3> barycentric_coordinates(const SurfaceMesh& mesh, const std::vector<int>& triangles,
                                          const std::vector<Vec3>& points) {
    std::vector<Vec3> out(points.size());
    for (size_t i = 0; i < points.size(); ++i) out[i] = barycentric_coordinates(mesh, triangles[i], points[i]);
    return out;
}

}  // namespace ccbn
