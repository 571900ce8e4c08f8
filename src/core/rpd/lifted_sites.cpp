#include "rpd/lifted_sites.h"

#include <algorithm>
#include <cmath>
#include <Eigen/Cholesky>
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

namespace {

/// The gradient g of the least-squares fit w_i ~ c + g.x_i (zero if the fit is degenerate).
Vec3 weight_gradient(const std::vector<Vec3>& sites, const std::vector<double>& weights) {
    if (sites.size() < 8) return Vec3::Zero();
    Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    const Vec3 origin = sites[0];  // centred coordinates keep the system well scaled
    for (size_t i = 0; i < sites.size(); ++i) {
        Eigen::Vector4d row(1, sites[i].x() - origin.x(), sites[i].y() - origin.y(), sites[i].z() - origin.z());
        normal += row * row.transpose();
        rhs += row * weights[i];
    }
    Eigen::Vector4d fit = normal.ldlt().solve(rhs);
    Vec3 g = fit.tail<3>();
    return g.allFinite() ? g : Vec3::Zero();
}

}  // namespace

LiftedSites::LiftedSites(const std::vector<Vec3>& sites, const std::vector<double>& weights) {
    const Vec3 t = -0.5 * weight_gradient(sites, weights);
    std::vector<double> flat(weights.size());
    for (size_t i = 0; i < weights.size(); ++i) flat[i] = weights[i] + 2 * t.dot(sites[i]);
    double top = flat.empty() ? 0.0 : *std::max_element(flat.begin(), flat.end());
    lifted_.resize(sites.size());
    for (size_t i = 0; i < sites.size(); ++i) {
        Vec3 x = sites[i] + t;
        lifted_[i] = Vec4(x.x(), x.y(), x.z(), std::sqrt(std::max(0.0, top - flat[i])));
    }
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
