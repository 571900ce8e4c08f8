#include "optimizer_options.h"

#include "optimize/optimizer_param_table.h"

namespace ccbn::cli {

OptimizerParams OptimizerOptions::resolved() const {
    OptimizerParams p = params;
    p.vertex_step = parse_vertex_step(vertex_step);
    p.step_rule = parse_step_rule(step_rule);
    p.solver = parse_linear_solver(solver);
    validate(p);
    return p;
}

void add_optimizer_options(CLI::App* cmd, OptimizerOptions& o) {
    cmd->add_option("--vertex-step", o.vertex_step, "Vertex optimization: lloyd or lbfgs");
    cmd->add_option("--step-rule", o.step_rule, "Newton step control: kmt (damped Newton) or armijo");
    cmd->add_option("--solver", o.solver, "Newton systems: cholesky (CHOLMOD) or cg");
    for (const OptimizerParamField& field : optimizer_param_fields()) {
        const std::string option = std::string("--") + field.name;
        if (field.real) cmd->add_option(option, o.params.*field.real, field.help);
        else cmd->add_option(option, o.params.*field.count, field.help);
    }
}

}  // namespace ccbn::cli
