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

/// `options` must outlive the parse (it is bound to the options).
void add_optimizer_options(CLI::App* cmd, OptimizerOptions& options);

}  // namespace ccbn::cli
