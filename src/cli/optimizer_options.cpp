#include "optimizer_options.h"

#include "util/errors.h"

namespace ccbn::cli {

OptimizerParams OptimizerOptions::resolved() const {
    OptimizerParams p = params;
    if (vertex_step == "lloyd") p.vertex_step = VertexStep::Lloyd;
    else if (vertex_step == "lbfgs") p.vertex_step = VertexStep::Lbfgs;
    else throw InputError("--vertex-step", "expected lloyd or lbfgs, got '" + vertex_step + "'");
    if (step_rule == "kmt") p.step_rule = StepRule::DampedNewton;
    else if (step_rule == "armijo") p.step_rule = StepRule::Armijo;
    else throw InputError("--step-rule", "expected kmt or armijo, got '" + step_rule + "'");
    if (solver == "cholesky") p.solver = LinearSolver::Cholesky;
    else if (solver == "cg") p.solver = LinearSolver::ConjugateGradient;
    else throw InputError("--solver", "expected cholesky or cg, got '" + solver + "'");
    validate(p);
    return p;
}

void add_optimizer_options(CLI::App* cmd, const std::shared_ptr<OptimizerOptions>& o) {
    OptimizerParams& p = o->params;
    cmd->add_option("--vertex-step", o->vertex_step, "Vertex optimization: lloyd or lbfgs");
    cmd->add_option("--step-rule", o->step_rule, "Newton step control: kmt (damped Newton) or armijo");
    cmd->add_option("--solver", o->solver, "Newton systems: cholesky (CHOLMOD) or cg");
    cmd->add_option("--alpha1", p.alpha1, "Weight threshold scale (delta_w = alpha1/n m^theta1)");
    cmd->add_option("--theta1", p.theta1, "Weight threshold exponent");
    cmd->add_option("--alpha2", p.alpha2, "Vertex threshold scale (delta_x = alpha2/n m^theta2)");
    cmd->add_option("--theta2", p.theta2, "Vertex threshold exponent");
    cmd->add_option("--capacity-tol", p.capacity_tolerance, "Relative capacity std the final weight phase reaches");
    cmd->add_option("--capacity-max-tol", p.capacity_max_tolerance, "... and the largest relative error of one cell");
    cmd->add_option("--max-weight-iterations", p.max_weight_iterations, "Newton iterations per weight phase");
    cmd->add_option("--max-vertex-iterations", p.max_vertex_iterations, "Iterations per vertex phase");
    cmd->add_option("--max-final-weight-iterations", p.max_final_weight_iterations, "Newton iterations of the final phase at most (it also stops when 10 gain less than 1%)");
    cmd->add_option("--max-outer-iterations", p.max_outer_iterations, "Weight + vertex rounds at most");
    cmd->add_option("--max-step-halvings", p.max_step_halvings, "Halvings of a weight step before the phase counts as stuck");
    cmd->add_option("--init-lloyd", p.init_lloyd_iterations, "Lloyd iterations of the initialization");
    cmd->add_option("--max-vertex-drift", p.max_vertex_drift, "End a vertex phase once the capacity rel std exceeds this");
    cmd->add_option("--noise", p.noise_sigma, "Randomness improvement: noise in mean neighbour distances (0: off)");
    cmd->add_option("--noise-vertex-iterations", p.noise_vertex_iterations, "Vertex iterations of the round after the noise");
    cmd->add_option("--regularity-spread", p.regularity_spread, "Neighbour distance spread (std/mean) below which a valence-6 point is regular");
}

}  // namespace ccbn::cli
