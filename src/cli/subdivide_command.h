#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn subdivide MESH --levels K -o OUT.(ply|off)`: 4^K times the triangles.
void add_subdivide_command(CLI::App& app);

}  // namespace ccbn::cli
