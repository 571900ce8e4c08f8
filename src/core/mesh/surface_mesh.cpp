#include "mesh/surface_mesh.h"

#include <Eigen/Geometry>

#include "spatial/morton_order.h"

namespace ccbn {

static Vec3 doubled_area_vector(const SurfaceMesh& mesh, int t) {
    const Vec3& a = mesh.corner(t, 0);
    return (mesh.corner(t, 1) - a).cross(mesh.corner(t, 2) - a);
}

double triangle_area(const SurfaceMesh& mesh, int t) { return 0.5 * doubled_area_vector(mesh, t).norm(); }

Vec3 triangle_normal(const SurfaceMesh& mesh, int t) {
    Vec3 n = doubled_area_vector(mesh, t);
    double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

double surface_area(const SurfaceMesh& mesh) {
    double sum = 0;
    for (int t = 0; t < mesh.triangle_count(); ++t) sum += triangle_area(mesh, t);
    return sum;
}

double density_integral(const SurfaceMesh& mesh) { return density_integral(mesh, mesh.density); }

double density_integral(const SurfaceMesh& mesh, const std::vector<double>& density) {
    double sum = 0;
    for (int t = 0; t < mesh.triangle_count(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        double mean = (density[tri[0]] + density[tri[1]] + density[tri[2]]) / 3.0;
        sum += triangle_area(mesh, t) * mean;
    }
    return sum;
}

void order_spatially(SurfaceMesh& mesh) {
    mesh.vertex_order = morton_order(mesh.positions);
    std::vector<Vec3> centroids(mesh.triangle_count());
    for (int t = 0; t < mesh.triangle_count(); ++t)
        centroids[t] = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
    mesh.triangle_order = morton_order(centroids);
}

double bounding_diagonal(const SurfaceMesh& mesh) {
    if (mesh.positions.empty()) return 0;
    Vec3 lo = mesh.positions[0], hi = lo;
    for (const Vec3& p : mesh.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

double density_at(const SurfaceMesh& mesh, int t, const Vec3& p) {
    const Triangle& tri = mesh.triangles[t];
    const Vec3 &a = mesh.positions[tri[0]], &b = mesh.positions[tri[1]], &c = mesh.positions[tri[2]];
    const Vec3 n = (b - a).cross(c - a);
    const double squared = n.squaredNorm();
    if (squared <= 0) return (mesh.density[tri[0]] + mesh.density[tri[1]] + mesh.density[tri[2]]) / 3;
    // Barycentric coordinates: the sub-triangles' areas over the triangle's.
    const double la = (c - b).cross(p - b).dot(n) / squared;
    const double lb = (a - c).cross(p - c).dot(n) / squared;
    return la * mesh.density[tri[0]] + lb * mesh.density[tri[1]] + (1 - la - lb) * mesh.density[tri[2]];
}

}  // namespace ccbn
