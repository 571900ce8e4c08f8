#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn analyze MESH --points P`: capacity error, valences, spacing, spectrum.
void add_analyze_command(CLI::App& app);

}  // namespace ccbn::cli
