#pragma once
// The optimizer's parameters as command line options, shared by the
// commands that run it (sample, bench sample).
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "optimize/optimizer_params.h"

namespace ccbn::cli {

struct OptimizerOptions {
    OptimizerParams params;
    std::string vertex_step = "lloyd", step_rule = "kmt", solver = "cholesky";
    /// Resolves the string choices into params. \throw InputError.
    OptimizerParams resolved() const;
};

void add_optimizer_options(CLI::App* cmd, const std::shared_ptr<OptimizerOptions>& options);

}  // namespace ccbn::cli
