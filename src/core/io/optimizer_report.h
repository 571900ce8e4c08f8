#pragma once
// The JSON report of a sampling run: parameters, seed, final capacity error,
// iteration counts, convergence history and timings.
#include <nlohmann/json.hpp>
#include <string>

#include "optimize/optimizer_params.h"
#include "optimize/optimizer_state.h"

namespace ccbn {

/// wall_seconds: the run's wall time (the step timings do not cover it all).
nlohmann::json optimizer_report(const OptimizerState& state, const OptimizerParams& params, int n,
                                const std::string& mesh_path, std::uint64_t seed, double wall_seconds);

}  // namespace ccbn
