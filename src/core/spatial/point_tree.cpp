#include "spatial/point_tree.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

namespace ccbn {

struct PointTree::Index {
    // nanoflann's dataset interface over the points.
    struct Cloud {
        const std::vector<Vec3>* points;
        size_t kdtree_get_point_count() const { return points->size(); }
        double kdtree_get_pt(size_t i, size_t dim) const { return (*points)[i][dim]; }
        template <class Box>
        bool kdtree_get_bbox(Box&) const { return false; }
    };
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, int>;

    Cloud cloud;
    Tree tree;
    explicit Index(const std::vector<Vec3>& points)
        : cloud{&points}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
        tree.buildIndex();
    }
};

PointTree::PointTree(const std::vector<Vec3>& points) : points_(points), index_(std::make_unique<Index>(points)) {}
PointTree::~PointTree() = default;

std::vector<std::pair<int, double>> PointTree::within(const Vec3& p, double radius) const {
    std::vector<std::pair<int, double>> found;
    nanoflann::SearchParams params;
    params.sorted = false;
    index_->tree.radiusSearch(p.data(), radius * radius, found, params);
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
        return a.second != b.second ? a.second < b.second : a.first < b.first;
    });
    return found;
}

void PointTree::within_unsorted(const Vec3& p, double radius, std::vector<std::pair<int, double>>& found) const {
    nanoflann::SearchParams params;
    params.sorted = false;
    index_->tree.radiusSearch(p.data(), radius * radius, found, params);
}

double PointTree::nearest_distance(const Vec3& p) const {
    if (points_.empty()) return INFINITY;
    int index = 0;
    double squared = 0;
    nanoflann::KNNResultSet<double, int> result(1);
    result.init(&index, &squared);
    index_->tree.findNeighbors(result, p.data(), nanoflann::SearchParams());
    return std::sqrt(squared);
}

double PointTree::nearest_other_distance(int i) const {
    if (points_.size() < 2) return INFINITY;
    int index[2];
    double squared[2];
    nanoflann::KNNResultSet<double, int> result(2);
    result.init(index, squared);
    index_->tree.findNeighbors(result, points_[i].data(), nanoflann::SearchParams());
    // Coincident points: the nearest "other" may come first or second.
    return std::sqrt(index[0] == i ? squared[1] : squared[0]);
}

}  // namespace ccbn
