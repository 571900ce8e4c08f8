#include "rpd/lifted_sites.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

namespace ccbn {

struct LiftedSites::Tree {
    // nanoflann's dataset interface over the lifted points.
    struct Cloud {
        const std::vector<Vec4>* points;
        size_t kdtree_get_point_count() const { return points->size(); }
        double kdtree_get_pt(size_t i, size_t dim) const { return (*points)[i][dim]; }
        template <class Box>
        bool kdtree_get_bbox(Box&) const { return false; }
    };
    using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 4, int>;

    Cloud cloud;
    Index index;
    explicit Tree(const std::vector<Vec4>& points)
        : cloud{&points}, index(4, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(12)) {
        index.buildIndex();
    }
};

LiftedSites::LiftedSites(const std::vector<Vec3>& sites, const std::vector<double>& weights) {
    max_weight_ = weights.empty() ? 0.0 : *std::max_element(weights.begin(), weights.end());
    lifted_.resize(sites.size());
    for (size_t i = 0; i < sites.size(); ++i)
        lifted_[i] = Vec4(sites[i].x(), sites[i].y(), sites[i].z(), std::sqrt(max_weight_ - weights[i]));
    tree_ = std::make_unique<Tree>(lifted_);
    spatial_order_.assign(tree_->index.vAcc.begin(), tree_->index.vAcc.end());
}

LiftedSites::~LiftedSites() = default;

int LiftedSites::nearest(const Vec3& x) const {
    Vec4 q = lift_point(x);
    int index = -1;
    double squared = 0;
    tree_->index.knnSearch(q.data(), 1, &index, &squared);
    return index;
}

int LiftedSites::nearest_k(const Vec4& q, int k, std::vector<int>& indices, std::vector<double>& squared) const {
    k = std::min(k, size());
    indices.resize(k);
    squared.resize(k);
    int found = static_cast<int>(tree_->index.knnSearch(q.data(), k, indices.data(), squared.data()));
    indices.resize(found);
    squared.resize(found);
    return found;
}

}  // namespace ccbn
