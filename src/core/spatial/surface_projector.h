#pragma once
// Exact closest points on the mesh (CGAL AABB tree), for projecting moved
// points back onto the surface and finding the triangle they lie in.
#include <memory>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct SurfacePoint {
    Vec3 position;
    int triangle;
};

class SurfaceProjector {
public:
    explicit SurfaceProjector(const SurfaceMesh& mesh);
    ~SurfaceProjector();
    SurfaceProjector(const SurfaceProjector&) = delete;
    SurfaceProjector& operator=(const SurfaceProjector&) = delete;

    /// The closest point of the surface to p (thread-safe).
    SurfacePoint closest(const Vec3& p) const;
    /// The same, searched from `hint`, a point of the surface (in its triangle).
    SurfacePoint closest(const Vec3& p, const SurfacePoint& hint) const;
    /// Projects every point in parallel.
    std::vector<SurfacePoint> closest_all(const std::vector<Vec3>& points) const;
    /// The same closest points, each searched from a point of the surface
    /// near it (where it was before it moved): the distance to the hint
    /// bounds the tree search from the start. Any hints give the exact
    /// closest points; near ones give them sooner.
    std::vector<SurfacePoint> closest_all(const std::vector<Vec3>& points, const std::vector<SurfacePoint>& hints) const;

private:
    struct Tree;
    std::unique_ptr<Tree> tree_;
};

}  // namespace ccbn
