#include "optimize/optimizer_params.h"

#include <cmath>

#include "util/errors.h"

namespace ccbn {
namespace {

void require_positive(double value, const char* option) {
    if (!std::isfinite(value) || value <= 0) throw InputError(option, "must be a positive finite number");
}

void require_count(int value, int low, const char* option) {
    if (value < low) throw InputError(option, "must be at least " + std::to_string(low));
}

}  // namespace

void validate(const OptimizerParams& p) {
    require_positive(p.alpha1, "--alpha1");
    require_positive(p.theta1, "--theta1");
    require_positive(p.alpha2, "--alpha2");
    require_positive(p.theta2, "--theta2");
    require_positive(p.capacity_tolerance, "--capacity-tol");
    require_positive(p.max_vertex_drift, "--max-vertex-drift");
    require_positive(p.capacity_max_tolerance, "--capacity-max-tol");
    if (!std::isfinite(p.noise_sigma) || p.noise_sigma < 0) throw InputError("--noise", "must be 0 or a positive number");
    if (p.noise_vertex_iterations < 0) throw InputError("--noise-vertex-iterations", "must be 0 or more");
    if (!std::isfinite(p.regularity_spread) || p.regularity_spread < 0)
        throw InputError("--regularity-spread", "must be 0 or a positive number");
    require_count(p.max_weight_iterations, 1, "--max-weight-iterations");
    require_count(p.max_vertex_iterations, 0, "--max-vertex-iterations");
    require_count(p.max_final_weight_iterations, 1, "--max-final-weight-iterations");
    require_count(p.max_outer_iterations, 1, "--max-outer-iterations");
    require_count(p.init_lloyd_iterations, 0, "--init-lloyd");
    require_count(p.max_step_halvings, 0, "--max-step-halvings");
    if (p.max_step_halvings > 60) throw InputError("--max-step-halvings", "must be at most 60");
}

const char* to_string(VertexStep step) { return step == VertexStep::Lloyd ? "lloyd" : "lbfgs"; }
const char* to_string(StepRule rule) { return rule == StepRule::DampedNewton ? "kmt" : "armijo"; }
const char* to_string(LinearSolver solver) { return solver == LinearSolver::Cholesky ? "cholesky" : "cg"; }

}  // namespace ccbn
