#include "remesh/hausdorff_distance.h"

#include "remesh/cgal_surface_mesh.h"  // the kernel first: distance.h needs it

#include <CGAL/Polygon_mesh_processing/distance.h>

namespace ccbn {

HausdorffDistance hausdorff_distance(const std::vector<Vec3>& a_positions, const std::vector<Triangle>& a_triangles,
                                     const std::vector<Vec3>& b_positions, const std::vector<Triangle>& b_triangles,
                                     double error_bound) {
    namespace PMP = CGAL::Polygon_mesh_processing;
    const CgalMesh a = cgal_surface_mesh(a_positions, a_triangles);
    const CgalMesh b = cgal_surface_mesh(b_positions, b_triangles);
    HausdorffDistance d;
    d.a_to_b = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(a, b, error_bound);
    d.b_to_a = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(b, a, error_bound);
    return d;
}

}  // namespace ccbn
