#include "spatial/surface_projector.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <tbb/parallel_for.h>

namespace ccbn {
namespace {

CGAL::Simple_cartesian<double>::Point_3 cgal_point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct SurfaceProjector::Tree {
    using Kernel = CGAL::Simple_cartesian<double>;
    using CgalTriangle = Kernel::Triangle_3;
    using Iterator = std::vector<CgalTriangle>::const_iterator;
    using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
    using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

    std::vector<CgalTriangle> triangles;
    AabbTree tree;
};

SurfaceProjector::SurfaceProjector(const SurfaceMesh& mesh) : tree_(std::make_unique<Tree>()) {
    auto point = [&](int v) { return cgal_point(mesh.positions[v]); };
    tree_->triangles.reserve(mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) tree_->triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
    tree_->tree.insert(tree_->triangles.begin(), tree_->triangles.end());
    tree_->tree.build();
    tree_->tree.accelerate_distance_queries();  // before any concurrent query
}

SurfaceProjector::~SurfaceProjector() = default;

namespace {

template <class Hit, class Triangles>
SurfacePoint surface_point(const Hit& hit, const Triangles& triangles) {
    return {Vec3(hit.first.x(), hit.first.y(), hit.first.z()), static_cast<int>(hit.second - triangles.begin())};
}

/// project(i) for every i < count, in parallel.
template <class Project>
std::vector<SurfacePoint> project_all(size_t count, const Project& project) {
    std::vector<SurfacePoint> out(count);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 256), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) out[i] = project(i);
    });
    return out;
}

}  // namespace

SurfacePoint SurfaceProjector::closest(const Vec3& p) const {
    return surface_point(tree_->tree.closest_point_and_primitive(cgal_point(p)), tree_->triangles);
}

SurfacePoint SurfaceProjector::closest(const Vec3& p, const SurfacePoint& hint) const {
    if (hint.triangle < 0 || hint.triangle >= static_cast<int>(tree_->triangles.size())) return closest(p);
    const auto from = std::make_pair(cgal_point(hint.position), tree_->triangles.begin() + hint.triangle);
    return surface_point(tree_->tree.closest_point_and_primitive(cgal_point(p), from), tree_->triangles);
}

std::vector<SurfacePoint> SurfaceProjector::closest_all(const std::vector<Vec3>& points) const {
    return project_all(points.size(), [&](size_t i) { return closest(points[i]); });
}

std::vector<SurfacePoint> SurfaceProjector::closest_all(const std::vector<Vec3>& points,
                                                        const std::vector<SurfacePoint>& hints) const {
    if (hints.size() != points.size()) return closest_all(points);
    return project_all(points.size(), [&](size_t i) { return closest(points[i], hints[i]); });
}

}  // namespace ccbn
