#pragma once
// The limited memory of L-BFGS (two-loop recursion), kept between vertex
// steps so that one step() is one quasi-Newton iteration.
#include <Eigen/Core>
#include <deque>
#include <vector>

namespace ccbn {

/// Points as one vector (x0, y0, z0, x1, ...), the variables of L-BFGS.
Eigen::VectorXd flatten(const std::vector<Eigen::Vector3d>& points);

class LbfgsMemory {
public:
    explicit LbfgsMemory(int capacity = 7) : capacity_(capacity) {}
    void clear() { pairs_.clear(); }
    bool empty() const { return pairs_.empty(); }
    /// Stores a step s and gradient change y; skipped unless s.y > 0 (curvature).
    void push(const Eigen::VectorXd& s, const Eigen::VectorXd& y);
    /// -H g, with H0 = (s.y / y.y) I from the newest pair, or `initial_scale` I.
    Eigen::VectorXd direction(const Eigen::VectorXd& g, const Eigen::VectorXd& initial_scale) const;

private:
    struct Pair {
        Eigen::VectorXd s, y;
        double rho;
    };
    int capacity_;
    std::deque<Pair> pairs_;
};

}  // namespace ccbn
