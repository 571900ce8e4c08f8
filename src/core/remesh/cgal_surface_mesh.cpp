#include "remesh/cgal_surface_mesh.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

namespace ccbn {

CgalMesh cgal_surface_mesh(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
    std::vector<CgalKernel::Point_3> points;
    points.reserve(positions.size());
    for (const Vec3& p : positions) points.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::vector<std::size_t>> faces;
    faces.reserve(triangles.size());
    for (const Triangle& t : triangles)
        if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
            faces.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, faces);
    CgalMesh mesh;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, mesh);
    return mesh;
}

}  // namespace ccbn
