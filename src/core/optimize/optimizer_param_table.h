#pragma once
// The optimizer's parameters by name, with what they do: the command line
// makes its options from this table ("--alpha1") and the Python module its
// keyword arguments ("alpha1", "capacity_tol"), so both take the same ones.
#include <string>
#include <vector>

#include "optimize/optimizer_params.h"

namespace ccbn {

struct OptimizerParamField {
    const char* name;  ///< as on the command line, without the dashes: "capacity-tol"
    const char* help;
    double OptimizerParams::*real = nullptr;  ///< one of the two is set
    int OptimizerParams::*count = nullptr;
};

const std::vector<OptimizerParamField>& optimizer_param_fields();

/// The named choices. \throw InputError naming the option for another word.
VertexStep parse_vertex_step(const std::string& word);
StepRule parse_step_rule(const std::string& word);
LinearSolver parse_linear_solver(const std::string& word);

}  // namespace ccbn
