#include "remesh/hausdorff_distance.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace ccbn {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// CGAL's distance needs a halfedge mesh; orienting the soup first splits
// the vertices where the triangles do not form a manifold, which moves no
// point of the surface, so the distance is the soup's.
Mesh halfedge_mesh(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
    std::vector<Kernel::Point_3> points;
    points.reserve(positions.size());
    for (const Vec3& p : positions) points.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::vector<std::size_t>> faces;
    faces.reserve(triangles.size());
    for (const Triangle& t : triangles)
        if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
            faces.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    PMP::orient_polygon_soup(points, faces);
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, faces, mesh);
    return mesh;
}

}  // namespace

HausdorffDistance hausdorff_distance(const std::vector<Vec3>& a_positions, const std::vector<Triangle>& a_triangles,
                                     const std::vector<Vec3>& b_positions, const std::vector<Triangle>& b_triangles,
                                     double error_bound) {
    const Mesh a = halfedge_mesh(a_positions, a_triangles);
    const Mesh b = halfedge_mesh(b_positions, b_triangles);
    HausdorffDistance d;
    d.a_to_b = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(a, b, error_bound);
    d.b_to_a = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(b, a, error_bound);
    return d;
}

}  // namespace ccbn
