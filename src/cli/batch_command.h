#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn batch DIR|LIST --out DIR -n N [sample options] [--jobs J]`.
void add_batch_command(CLI::App& app);

}  // namespace ccbn::cli
