#include "remesh/isotropic_remeshing_baseline.h"

#include "remesh/cgal_surface_mesh.h"  // the kernel first: remesh.h needs it

#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <cmath>
#include <cstdlib>
#include <map>

namespace ccbn {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

IsotropicRemesh remesh_once(const SurfaceMesh& input, const FeatureCurves& features, double length) {
    CgalMesh mesh = cgal_surface_mesh(input.positions, input.triangles);
    // Constrained: the curve edges (found by their end positions, as orienting
    // the soup may have split vertices) and the boundary.
    std::map<std::pair<std::array<double, 3>, std::array<double, 3>>, bool> curve;
    auto key = [](const CgalKernel::Point_3& p) { return std::array<double, 3>{p.x(), p.y(), p.z()}; };
    for (const auto& e : features.edges) {
        const Vec3 &a = input.positions[e[0]], &b = input.positions[e[1]];
        const std::array<double, 3> ka{a.x(), a.y(), a.z()}, kb{b.x(), b.y(), b.z()};
        curve[{std::min(ka, kb), std::max(ka, kb)}] = true;
    }
    auto constrained = mesh.add_property_map<CgalMesh::Edge_index, bool>("e:constrained", false).first;
    for (CgalMesh::Edge_index e : mesh.edges()) {
        const auto ka = key(mesh.point(mesh.vertex(e, 0))), kb = key(mesh.point(mesh.vertex(e, 1)));
        if (mesh.is_border(e) || curve.count({std::min(ka, kb), std::max(ka, kb)})) constrained[e] = true;
    }
    PMP::isotropic_remeshing(faces(mesh), length, mesh,
                             CGAL::parameters::number_of_iterations(5).edge_is_constrained_map(constrained).relax_constraints(true));
    mesh.collect_garbage();
    IsotropicRemesh out;
    out.edge_length = length;
    for (CgalMesh::Vertex_index v : mesh.vertices()) {
        const CgalKernel::Point_3& p = mesh.point(v);
        out.positions.emplace_back(p.x(), p.y(), p.z());
    }
    for (CgalMesh::Face_index f : mesh.faces()) {
        Triangle t;
        int k = 0;
        for (CgalMesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++ % 3] = static_cast<int>(v);
        out.triangles.push_back(t);
    }
    return out;
}

}  // namespace

// An equilateral triangulation of area A with V vertices has about 2V
// triangles of area sqrt(3)/4 L^2, so L = sqrt(2 A / (sqrt(3) V)); the count
// goes as 1/L^2, which corrects the length between runs.
IsotropicRemesh cgal_isotropic_remeshing(const SurfaceMesh& mesh, int vertices, const FeatureCurves& features) {
    double length = std::sqrt(2 * surface_area(mesh) / (std::sqrt(3.0) * vertices));
    IsotropicRemesh best;
    for (int run = 1; run <= 5; ++run) {
        IsotropicRemesh attempt = remesh_once(mesh, features, length);
        attempt.runs = run;
        const int count = static_cast<int>(attempt.positions.size());
        if (best.positions.empty() || std::abs(count - vertices) < std::abs(static_cast<int>(best.positions.size()) - vertices))
            best = std::move(attempt);
        best.runs = run;
        if (std::abs(count - vertices) <= vertices / 100) break;
        length *= std::sqrt(static_cast<double>(count) / vertices);
    }
    return best;
}

}  // namespace ccbn
