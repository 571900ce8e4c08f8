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
/// The remesh's measures, and where the density was raised.
nlohmann::json remesh_run_json(const RemeshRun& run);
/// A few lines: counts, the topology against the input's, angles, distance,
/// shares, repairs and raised densities.
std::string remesh_summary(const RemeshRun& run);

}  // namespace ccbn
