#include "optimize/newton_trial_weights.h"

#include <cmath>

namespace ccbn {

std::vector<double> newton_trial_weights(const RestrictedPowerDiagram& rpd, const std::vector<double>& weights,
                                         const Eigen::VectorXd& dw, const std::vector<double>& targets,
                                         double tau) {
    const size_t n = weights.size();
    std::vector<double> neighbour_sum(n, 0.0), diagonal(n, 0.0);
    for (const NeighbourPair& p : rpd.neighbours) {
        neighbour_sum[p.i] += p.hessian * dw[p.j], diagonal[p.i] += p.hessian;
        neighbour_sum[p.j] += p.hessian * dw[p.i], diagonal[p.j] += p.hessian;
    }
    std::vector<double> trial(n);
    for (size_t i = 0; i < n; ++i) {
        double step = dw[i];
        const double held = rpd.capacity[i];
        if (held > 0 && diagonal[i] > 0) {
            const double q = 1 + tau * (targets[i] / held - 1);  // the trial's target over what the cell holds
            const double neighbours = neighbour_sum[i] / diagonal[i];
            if (q > kShapedGrowth) step = neighbours + 2 / (1 + std::sqrt(q)) * (dw[i] - neighbours);
        }
        trial[i] = weights[i] + tau * step;
    }
    return trial;
}

}  // namespace ccbn
