#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn bench rpd MESH --random N [--threads K] [--runs R]`
void add_bench_command(CLI::App& app);

}  // namespace ccbn::cli
