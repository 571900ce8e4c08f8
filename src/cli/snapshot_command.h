#pragma once
#include <CLI/CLI.hpp>

namespace ccbn::cli {

/// `ccbn snapshot MESH [--points P | --random N] [--color ...] [--view V.json] [--size WxH] -o OUT.png`
void add_snapshot_command(CLI::App& app);

}  // namespace ccbn::cli
