#pragma once
// A session: everything a user set up and reached in the viewer, in one
// JSON file that the viewer reopens exactly and `ccbn sample --session`
// runs in batch. The mesh is named by path (relative to the session file's
// folder when written so); the density, points, weights and pins are stored
// in full, each double with 17 significant digits, so reopening gives the
// same bits, and with them the phase the run had reached. The viewer's own state (camera, colouring) is kept as an
// opaque JSON object the core does not read.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mesh/surface_mesh.h"
#include "optimize/optimizer_params.h"
#include "optimize/optimizer_state.h"

namespace ccbn {

struct Session {
    std::string mesh;              ///< as written in the file
    std::vector<double> density;   ///< per vertex; empty: the mesh's own
    std::string features = "none"; ///< as the --features option
    /// The feature edges as drawn (mesh vertex pairs); when present they are the features.
    std::vector<std::pair<int, int>> feature_edges;
    int n = 0;
    std::uint64_t seed = 1;
    std::string classes, shares;   ///< as --classes and --class-shares; empty: one class
    OptimizerParams params;
    std::vector<Vec3> points;      ///< empty: none yet (a run from random points)
    std::vector<double> weights;   ///< one per point
    std::vector<char> pinned;      ///< one per point, or empty
    /// With points: the phase the run had reached, where it goes on; none: a weight phase.
    std::optional<RunProgress> progress;
    nlohmann::json view = nlohmann::json::object();
};

/// Atomically. \throw OutputError naming the file.
void write_session(const std::string& path, const Session& session);
/// \throw InputError naming the file and what is wrong (not JSON, a missing
/// or mistyped field, counts that disagree, non-finite numbers).
Session read_session(const std::string& path);
/// The session's mesh path, relative paths taken from the session file's folder.
std::string session_mesh_path(const std::string& session_path, const Session& session);

}  // namespace ccbn
