#pragma once
// The JSON report of a sampling run: parameters, seed, final capacity error,
// iteration counts, convergence history and timings.
#include <nlohmann/json.hpp>
#include <string>

#include "optimize/capacity_optimizer.h"

namespace ccbn::cli {

nlohmann::json optimizer_report(const CapacityOptimizer& optimizer, const std::string& mesh_path, std::uint64_t seed,
                                double wall_seconds);

}  // namespace ccbn::cli
