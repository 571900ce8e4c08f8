#include "spatial/surface_projector.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <tbb/parallel_for.h>

namespace ccbn {

struct SurfaceProjector::Tree {
    using Kernel = CGAL::Simple_cartesian<double>;
    using Point = Kernel::Point_3;
    using CgalTriangle = Kernel::Triangle_3;
    using Iterator = std::vector<CgalTriangle>::const_iterator;
    using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
    using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

    std::vector<CgalTriangle> triangles;
    AabbTree tree;
};

SurfaceProjector::SurfaceProjector(const SurfaceMesh& mesh) : tree_(std::make_unique<Tree>()) {
    auto point = [&](int v) {
        const Vec3& p = mesh.positions[v];
        return Tree::Point(p.x(), p.y(), p.z());
    };
    tree_->triangles.reserve(mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) tree_->triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
    tree_->tree.insert(tree_->triangles.begin(), tree_->triangles.end());
    tree_->tree.build();
    tree_->tree.accelerate_distance_queries();  // before any concurrent query
}

SurfaceProjector::~SurfaceProjector() = default;

SurfacePoint SurfaceProjector::closest(const Vec3& p) const {
    auto hit = tree_->tree.closest_point_and_primitive(Tree::Point(p.x(), p.y(), p.z()));
    int triangle = static_cast<int>(hit.second - tree_->triangles.begin());
    return {Vec3(hit.first.x(), hit.first.y(), hit.first.z()), triangle};
}

SurfacePoint SurfaceProjector::closest(const Vec3& p, const SurfacePoint& hint) const {
    if (hint.triangle < 0 || hint.triangle >= static_cast<int>(tree_->triangles.size())) return closest(p);
    const Tree::Point near(hint.position.x(), hint.position.y(), hint.position.z());
    auto hit = tree_->tree.closest_point_and_primitive(Tree::Point(p.x(), p.y(), p.z()),
                                                       {near, tree_->triangles.begin() + hint.triangle});
    int triangle = static_cast<int>(hit.second - tree_->triangles.begin());
    return {Vec3(hit.first.x(), hit.first.y(), hit.first.z()), triangle};
}

std::vector<SurfacePoint> SurfaceProjector::closest_all(const std::vector<Vec3>& points) const {
    std::vector<SurfacePoint> out(points.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, points.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) out[i] = closest(points[i]);
    });
    return out;
}

std::vector<SurfacePoint> SurfaceProjector::closest_all(const std::vector<Vec3>& points,
                                                        const std::vector<SurfacePoint>& hints) const {
    if (hints.size() != points.size()) return closest_all(points);
    std::vector<SurfacePoint> out(points.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, points.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) out[i] = closest(points[i], hints[i]);
    });
    return out;
}

}  // namespace ccbn
