#pragma once
// A remesh's measures as JSON (ccbn remesh --report) and as the lines the
// command prints.
#include <nlohmann/json.hpp>
#include <string>

#include "remesh/surface_remeshing.h"

namespace ccbn {

nlohmann::json topology_json(const SurfaceTopology& topology);
nlohmann::json repairs_json(const RemeshRepairs& repairs);
nlohmann::json remesh_json(const Remesh& remesh);
/// A few lines: counts, the topology against the input's, angles, distance, shares.
std::string remesh_summary(const Remesh& remesh);

}  // namespace ccbn
