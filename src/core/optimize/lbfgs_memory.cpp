#include "optimize/lbfgs_memory.h"

#include <vector>

namespace ccbn {

Eigen::VectorXd flatten(const std::vector<Eigen::Vector3d>& points) {
    Eigen::VectorXd x(3 * points.size());
    for (size_t i = 0; i < points.size(); ++i) x.segment<3>(3 * i) = points[i];
    return x;
}

void LbfgsMemory::push(const Eigen::VectorXd& s, const Eigen::VectorXd& y) {
    double sy = s.dot(y);
    if (!(sy > 1e-16 * s.norm() * y.norm())) return;
    pairs_.push_back({s, y, 1.0 / sy});
    if (static_cast<int>(pairs_.size()) > capacity_) pairs_.pop_front();
}

Eigen::VectorXd LbfgsMemory::direction(const Eigen::VectorXd& g, const Eigen::VectorXd& initial_scale) const {
    Eigen::VectorXd q = g;
    std::vector<double> alpha(pairs_.size());
    for (int k = static_cast<int>(pairs_.size()) - 1; k >= 0; --k) {
        alpha[k] = pairs_[k].rho * pairs_[k].s.dot(q);
        q -= alpha[k] * pairs_[k].y;
    }
    if (pairs_.empty()) {
        q = q.cwiseProduct(initial_scale);
    } else {
        const Pair& last = pairs_.back();
        q *= last.s.dot(last.y) / last.y.squaredNorm();
    }
    for (size_t k = 0; k < pairs_.size(); ++k) {
        double beta = pairs_[k].rho * pairs_[k].y.dot(q);
        q += (alpha[k] - beta) * pairs_[k].s;
    }
    return -q;
}

}  // namespace ccbn
