#pragma once
// What the viewer does on a machine without a display: say so, then let the
// command line (next to this binary) write a snapshot and a point set.
#include <string>

namespace ccbn::viewer {

/// Runs `ccbn` from this binary's folder; returns its exit code.
int run_headless_fallback(const std::string& mesh_path, const std::string& reason);

}  // namespace ccbn::viewer
