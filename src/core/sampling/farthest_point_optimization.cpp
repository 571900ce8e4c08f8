#include "sampling/farthest_point_optimization.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "analysis/spacing_statistics.h"
#include "rpd/restricted_power_diagram.h"
#include "spatial/point_tree.h"
#include "spatial/surface_projector.h"

namespace ccbn {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay2 = CGAL::Delaunay_triangulation_2<Kernel>;
using Point2 = Kernel::Point_2;

std::vector<std::vector<int>> neighbour_lists(const RestrictedPowerDiagram& rpd) {
    std::vector<std::vector<int>> lists(rpd.site_count());
    for (const NeighbourPair& p : rpd.neighbours) lists[p.i].push_back(p.j), lists[p.j].push_back(p.i);
    return lists;
}

bool inside(const std::vector<Point2>& polygon, const Point2& p) {  // even-odd rule
    bool in = false;
    for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Point2 &a = polygon[i], &b = polygon[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            in = !in;
    }
    return in;
}

/// The farthest point optimization of one point, with the others fixed.
class PointMover {
public:
    PointMover(const SurfaceMesh& mesh, const SurfaceProjector& projector, double rho_mean)
        : mesh_(mesh), projector_(projector), rho_mean_(rho_mean) {}

    double scale(int triangle, const Vec3& p) const { return std::sqrt(density_at(mesh_, triangle, p) / rho_mean_); }

    /// The smallest distance from p to the points of `near`, each pair in the
    /// mean of its two local scales (so that neither side of a density
    /// gradient is favoured).
    double nearest(const Vec3& p, double s, const std::vector<int>& near, const std::vector<Vec3>& x,
                   const std::vector<int>& triangle, int self) const {
        double best = INFINITY;
        for (int j : near)
            if (j != self) best = std::min(best, (x[j] - p).norm() * 0.5 * (s + scale(triangle[j], x[j])));
        return best;
    }

    /// Moves point i to the centre of the largest empty circle of its ring
    /// if that raises its distance to the points around; true if it moved.
    bool move(int i, const std::vector<int>& ring, const std::vector<int>& around, std::vector<Vec3>& x,
              std::vector<int>& triangle) const {
        if (ring.size() < 3) return false;
        const Vec3 normal = triangle_normal(mesh_, triangle[i]);
        if (normal.squaredNorm() == 0) return false;
        const Vec3 e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
        std::vector<std::pair<double, Point2>> by_angle;
        for (int j : ring) {
            const Vec3 d = x[j] - x[i];
            const Point2 q(d.dot(e1), d.dot(e2));
            by_angle.push_back({std::atan2(q.y(), q.x()), q});
        }
        std::sort(by_angle.begin(), by_angle.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<Point2> polygon;
        for (const auto& [angle, q] : by_angle) polygon.push_back(q);
        Delaunay2 dt(polygon.begin(), polygon.end());
        double best_radius = -1;
        Point2 best_centre(0, 0);
        for (auto face = dt.finite_faces_begin(); face != dt.finite_faces_end(); ++face) {
            const Point2 &a = face->vertex(0)->point(), &b = face->vertex(1)->point(), &c = face->vertex(2)->point();
            if (CGAL::collinear(a, b, c)) continue;
            const Point2 centre = CGAL::circumcenter(a, b, c);
            if (!inside(polygon, CGAL::centroid(a, b, c)) || !inside(polygon, centre)) continue;
            const double radius = std::sqrt(CGAL::squared_distance(centre, a));
            if (radius > best_radius) best_radius = radius, best_centre = centre;
        }
        // Candidates: the largest empty circle's centre, and the ring's centre
        // (where the tangent plane bends too much for the circle to land
        // inside the ring, as on tubes and tips); the move keeps the better.
        std::vector<Vec3> candidates;
        if (best_radius > 0) candidates.push_back(x[i] + best_centre.x() * e1 + best_centre.y() * e2);
        Vec3 centre = Vec3::Zero();
        for (int j : ring) centre += x[j];
        candidates.push_back(centre / double(ring.size()));
        double best = nearest(x[i], scale(triangle[i], x[i]), around, x, triangle, i);
        bool moved_any = false;
        for (const Vec3& c : candidates) {
            const SurfacePoint moved = projector_.closest(c);
            const double after =
                nearest(moved.position, scale(moved.triangle, moved.position), around, x, triangle, i);
            if (!(after > best)) continue;
            best = after;
            x[i] = moved.position;
            triangle[i] = moved.triangle;
            moved_any = true;
        }
        return moved_any;
    }

private:
    const SurfaceMesh& mesh_;
    const SurfaceProjector& projector_;
    double rho_mean_;
};

/// The smallest and the mean scaled nearest-neighbour distance (a kd-tree).
std::pair<double, double> nearest_distances(const PointMover& mover, const std::vector<Vec3>& x,
                                            const std::vector<int>& triangle) {
    const PointTree tree(x);
    double smallest = INFINITY, sum = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        const double d = tree.nearest_other_distance(int(i)) * mover.scale(triangle[i], x[i]);
        smallest = std::min(smallest, d);
        sum += d;
    }
    return {smallest, sum / x.size()};
}

/// The points whose distance a move of i can change: its ring, the ring of
/// the ring, and every point near in space (across a thin part, another
/// sheet's points are close without being neighbours on the surface), from
/// the sweep's start; a point moves less than a spacing in a sweep.
std::vector<int> points_around(const std::vector<std::vector<int>>& rings, const PointTree& start,
                               const std::vector<Vec3>& start_points, double reach, int i,
                               std::vector<std::pair<int, double>>& near) {
    std::vector<int> around = rings[i];
    for (int j : rings[i]) around.insert(around.end(), rings[j].begin(), rings[j].end());
    start.within_unsorted(start_points[i], reach, near);  // sorted with the rest below
    for (const auto& [j, squared] : near) around.push_back(j);
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    return around;
}

}  // namespace

FpoResult farthest_point_optimization(const SurfaceMesh& mesh, const std::vector<Vec3>& initial,
                                      const FpoParams& params, const std::function<void(int, double)>& progress) {
    const SurfaceProjector projector(mesh);
    const PointMover mover(mesh, projector, density_integral(mesh) / surface_area(mesh));
    FpoResult result;
    for (const SurfacePoint& p : projector.closest_all(initial)) {
        result.points.push_back(p.position);
        result.triangle.push_back(p.triangle);
    }
    const std::vector<double> zero(result.points.size(), 0.0);
    double last_mean = 0;
    for (int sweep = 0;; ++sweep) {
        // The neighbours of this sweep: the restricted Delaunay triangulation of its start.
        const auto rings = neighbour_lists(compute_restricted_power_diagram(mesh, result.points, zero));
        const auto [smallest, mean] = nearest_distances(mover, result.points, result.triangle);
        result.min_distance.push_back(smallest);
        if (progress) progress(sweep, smallest);
        // A point that cannot move (on an open boundary its ring does not
        // surround it) can hold the smallest distance for good: the sweeps go
        // on while either distance grows.
        const size_t k = result.min_distance.size();
        const bool stalled = k > 1 && smallest <= result.min_distance[k - 2] * (1 + params.min_gain) &&
                             mean <= last_mean * (1 + params.min_gain);
        last_mean = mean;
        if (sweep >= params.max_sweeps || stalled) break;
        const std::vector<Vec3> start_points = result.points;
        const PointTree start(start_points);
        const double reach = 3 * hexagonal_spacing(surface_area(mesh), int(start_points.size()));
        std::vector<std::pair<int, double>> near;
        for (size_t i = 0; i < result.points.size(); ++i)
            mover.move(int(i), rings[i], points_around(rings, start, start_points, reach, int(i), near), result.points,
                       result.triangle);
        result.sweeps = sweep + 1;
    }
    return result;
}

}  // namespace ccbn
