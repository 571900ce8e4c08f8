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
    /// Projects every point in parallel.
    std::vector<SurfacePoint> closest_all(const std::vector<Vec3>& points) const;

private:
    struct Tree;
    std::unique_ptr<Tree> tree_;
};

}  // namespace ccbn
