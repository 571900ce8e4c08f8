#pragma once
// What the viewer does on a machine without a display: say so, then let the
// command line (next to this binary) sample the mesh with the options the
// window would have used and write a point set and a snapshot of the 3D view.
#include <string>

namespace ccbn::viewer {

struct HeadlessRequest {
    std::string mesh;
    int n = 2000;
    int seed = 1;
    std::string features = "none";
    std::string snapshot = "ccbn-snapshot.png";  ///< --screenshot, or the default name
    std::string points = "ccbn-points.ply";
    std::string size = "1280x720";               ///< --view-size, or the window's size
};

/// Runs `ccbn sample` and `ccbn snapshot` from this binary's folder; returns
/// the exit code (2: written, short of the capacity tolerance).
int run_headless_fallback(const HeadlessRequest& request, const std::string& reason);

}  // namespace ccbn::viewer
