#pragma once
// A kd-tree over 3D points (nanoflann) for the neighbour queries of the
// baselines and the analysis: radius searches and nearest neighbours.
#include <memory>
#include <utility>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

class PointTree {
public:
    /// Keeps a reference: `points` must outlive the tree.
    explicit PointTree(const std::vector<Vec3>& points);
    ~PointTree();
    PointTree(const PointTree&) = delete;
    PointTree& operator=(const PointTree&) = delete;

    /// (index, squared distance) of every point within `radius` of p, sorted
    /// by distance then index (thread-safe).
    std::vector<std::pair<int, double>> within(const Vec3& p, double radius) const;
    /// The same into `found` (cleared first), in the tree's own order, which
    /// is fixed: for the hot loops over every point's neighbours.
    void within_unsorted(const Vec3& p, double radius, std::vector<std::pair<int, double>>& found) const;
    /// Distance from p to the nearest point of the tree (infinity if empty).
    double nearest_distance(const Vec3& p) const;
    /// Distance from point i to its nearest other point (infinity if alone).
    double nearest_other_distance(int i) const;

private:
    struct Index;
    const std::vector<Vec3>& points_;
    std::unique_ptr<Index> index_;
};

}  // namespace ccbn
