#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn rpd MESH (--points P | --random N) [--json] [--cells-out FILE]`
void add_rpd_command(CLI::App& app);

}  // namespace ccbn::cli
