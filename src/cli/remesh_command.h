#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn remesh MESH -n N -o OUT.(ply|off|obj)`: a sample's restricted
/// regular triangulation, or that of `--points P.ply` (with weights).
void add_remesh_command(CLI::App& app);

}  // namespace ccbn::cli
