#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn compare MESH -n N --methods ... --out DIR`: the paper's Section 5 as a report.
void add_compare_command(CLI::App& app);

}  // namespace ccbn::cli
