#pragma once
// The surface every algorithm works on: a triangle soup with one density value
// per vertex, interpolated linearly over each triangle. Plain arrays, no
// topology: the restricted power diagram needs none, and non-manifold input
// stays usable as it is.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace ccbn {

using Vec3 = Eigen::Vector3d;
using Triangle = std::array<int, 3>;

struct SurfaceMesh {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;
    std::vector<double> density;  ///< one strictly positive value per vertex
    /// The vertices and the triangles (by centroid) along a Morton curve, for
    /// work that should walk the surface coherently (the RPD); empty or of
    /// the wrong size: index order.
    std::vector<int> vertex_order;
    std::vector<int> triangle_order;

    int vertex_count() const { return static_cast<int>(positions.size()); }
    int triangle_count() const { return static_cast<int>(triangles.size()); }
    const Vec3& corner(int t, int k) const { return positions[triangles[t][k]]; }
};

double triangle_area(const SurfaceMesh& mesh, int t);
Vec3 triangle_normal(const SurfaceMesh& mesh, int t);  ///< unit, or zero if degenerate
double surface_area(const SurfaceMesh& mesh);
/// Integral of the linear density over the surface (m_gamma in the paper).
double density_integral(const SurfaceMesh& mesh);
/// The same for another per-vertex density on the mesh's triangles.
double density_integral(const SurfaceMesh& mesh, const std::vector<double>& density);
/// The linear density of triangle t at p (p in or near the triangle's plane).
double density_at(const SurfaceMesh& mesh, int t, const Vec3& p);
/// Sets mesh.vertex_order and mesh.triangle_order (again after the mesh changes).
void order_spatially(SurfaceMesh& mesh);
/// Axis-aligned bounding box diagonal length.
double bounding_diagonal(const SurfaceMesh& mesh);

}  // namespace ccbn
