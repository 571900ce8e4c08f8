#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn sample MESH -n N [options] -o OUT [--report R.json] [--quiet]`
void add_sample_command(CLI::App& app);

}  // namespace ccbn::cli
