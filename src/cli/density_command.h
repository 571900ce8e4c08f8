#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn density MESH --mode lfs -o OUT.ply`: the sampling density per vertex.
void add_density_command(CLI::App& app);

}  // namespace ccbn::cli
