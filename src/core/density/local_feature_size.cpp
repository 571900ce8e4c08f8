#include "density/local_feature_size.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "spatial/point_tree.h"

namespace ccbn {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel>;

Vec3 to_vec(const Kernel::Point_3& p) { return Vec3(p.x(), p.y(), p.z()); }

/// A tetrahedron of four (nearly) co-circular points, as regular grids make
/// them: its circumcentre is undetermined along the circle's axis, and would
/// pass for a far pole.
bool is_flat(Delaunay::Cell_handle c) {
    Vec3 p[4];
    for (int k = 0; k < 4; ++k) p[k] = to_vec(c->vertex(k)->point());
    double longest = 0;
    for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (p[a] - p[b]).norm());
    const double volume6 = std::abs((p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]));
    return volume6 <= 1e-9 * longest * longest * longest;
}

/// For a vertex on the convex hull, the outward direction: the sum of the
/// outward normals of its hull facets (each the finite facet of an infinite
/// cell, oriented away from the finite cell behind it). Zero otherwise.
Vec3 hull_direction(const Delaunay& dt, const std::vector<Delaunay::Cell_handle>& cells) {
    Vec3 out = Vec3::Zero();
    for (Delaunay::Cell_handle c : cells) {
        if (!dt.is_infinite(c)) continue;
        const int inf = c->index(dt.infinite_vertex());
        Vec3 corner[3];
        for (int k = 0, m = 0; k < 4; ++k)
            if (k != inf) corner[m++] = to_vec(c->vertex(k)->point());
        Delaunay::Cell_handle behind = c->neighbor(inf);
        const Vec3 inside = to_vec(behind->vertex(behind->index(c))->point());
        Vec3 normal = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
        if (normal.dot(inside - corner[0]) > 0) normal = -normal;
        if (normal.norm() > 0) out += normal.normalized();
    }
    return out;
}

/// The poles of each vertex (Amenta and Bern): p+ the farthest vertex of its
/// Voronoi cell, p- the farthest on the other side, (p - v).(p+ - v) < 0.
/// A hull vertex's cell is unbounded: p+ is at infinity along the hull's
/// outward direction and bounds nothing, so only p- is kept.
std::vector<Vec3> voronoi_poles(const SurfaceMesh& mesh) {
    Delaunay dt;
    std::vector<Delaunay::Vertex_handle> handle(mesh.vertex_count());
    Delaunay::Vertex_handle hint;
    for (int v = 0; v < mesh.vertex_count(); ++v) {
        const Vec3& p = mesh.positions[v];
        hint = handle[v] = dt.insert(Kernel::Point_3(p.x(), p.y(), p.z()), hint == Delaunay::Vertex_handle() ? dt.infinite_vertex() : hint);
    }
    std::vector<Vec3> poles;
    if (dt.dimension() < 3) return poles;  // all vertices in one plane: no cells, no medial axis
    std::vector<Delaunay::Cell_handle> cells;
    std::vector<Vec3> corners;
    for (int v = 0; v < mesh.vertex_count(); ++v) {
        cells.clear();
        dt.incident_cells(handle[v], std::back_inserter(cells));
        const Vec3& x = mesh.positions[v];
        corners.clear();
        for (Delaunay::Cell_handle c : cells)
            if (!dt.is_infinite(c) && !is_flat(c)) corners.push_back(to_vec(dt.dual(c)));
        if (corners.empty()) continue;
        Vec3 plus_direction = hull_direction(dt, cells);
        if (plus_direction.norm() == 0) {
            auto far = std::max_element(corners.begin(), corners.end(), [&](const Vec3& a, const Vec3& b) {
                return (a - x).squaredNorm() < (b - x).squaredNorm();
            });
            poles.push_back(*far);
            plus_direction = *far - x;
        }
        double best = -1;
        Vec3 minus;
        for (const Vec3& p : corners)
            if ((p - x).dot(plus_direction) < 0 && (p - x).squaredNorm() > best) best = (p - x).squaredNorm(), minus = p;
        if (best >= 0) poles.push_back(minus);
    }
    return poles;
}

}  // namespace

std::vector<double> local_feature_size(const SurfaceMesh& mesh) {
    const std::vector<Vec3> poles = voronoi_poles(mesh);
    const double floor = 1e-6 * bounding_diagonal(mesh);
    std::vector<double> lfs(mesh.vertex_count(), bounding_diagonal(mesh));
    if (poles.empty()) return lfs;
    PointTree tree(poles);
    for (int v = 0; v < mesh.vertex_count(); ++v) lfs[v] = std::max(floor, tree.nearest_distance(mesh.positions[v]));
    return lfs;
}

}  // namespace ccbn
