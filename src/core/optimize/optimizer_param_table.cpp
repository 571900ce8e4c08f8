#include "optimize/optimizer_param_table.h"

#include "util/errors.h"

namespace ccbn {

const std::vector<OptimizerParamField>& optimizer_param_fields() {
    using P = OptimizerParams;
    static const std::vector<OptimizerParamField> fields = {
        {"alpha1", "Weight threshold scale (delta_w = alpha1/n m^theta1)", &P::alpha1},
        {"theta1", "Weight threshold exponent", &P::theta1},
        {"alpha2", "Vertex threshold scale (delta_x = alpha2/n m^theta2)", &P::alpha2},
        {"theta2", "Vertex threshold exponent", &P::theta2},
        {"capacity-tol", "Relative capacity std the final weight phase reaches", &P::capacity_tolerance},
        {"capacity-max-tol", "... and the largest relative error of one cell", &P::capacity_max_tolerance},
        {"max-weight-iterations", "Newton iterations per weight phase", nullptr, &P::max_weight_iterations},
        {"max-vertex-iterations", "Iterations per vertex phase", nullptr, &P::max_vertex_iterations},
        {"max-final-weight-iterations",
         "Newton iterations of the final phase at most (it also stops when 10 gain less than 1%)", nullptr,
         &P::max_final_weight_iterations},
        {"max-outer-iterations", "Weight + vertex rounds at most", nullptr, &P::max_outer_iterations},
        {"max-step-halvings", "Halvings of a weight step before the phase counts as stuck", nullptr,
         &P::max_step_halvings},
        {"init-lloyd", "Lloyd iterations of the initialization", nullptr, &P::init_lloyd_iterations},
        {"max-vertex-drift", "End a vertex phase once the capacity rel std exceeds this", &P::max_vertex_drift},
        {"noise", "Randomness improvement: noise in mean neighbour distances (0: off)", &P::noise_sigma},
        {"noise-vertex-iterations", "Vertex iterations of the round after the noise", nullptr,
         &P::noise_vertex_iterations},
        {"regularity-spread", "Neighbour distance spread (std/mean) below which a valence-6 point is regular",
         &P::regularity_spread},
    };
    return fields;
}

VertexStep parse_vertex_step(const std::string& word) {
    if (word == "lloyd") return VertexStep::Lloyd;
    if (word == "lbfgs") return VertexStep::Lbfgs;
    throw InputError("--vertex-step", "expected lloyd or lbfgs, got '" + word + "'");
}

StepRule parse_step_rule(const std::string& word) {
    if (word == "kmt") return StepRule::DampedNewton;
    if (word == "armijo") return StepRule::Armijo;
    throw InputError("--step-rule", "expected kmt or armijo, got '" + word + "'");
}

LinearSolver parse_linear_solver(const std::string& word) {
    if (word == "cholesky") return LinearSolver::Cholesky;
    if (word == "cg") return LinearSolver::ConjugateGradient;
    throw InputError("--solver", "expected cholesky or cg, got '" + word + "'");
}

}  // namespace ccbn
