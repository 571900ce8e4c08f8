#pragma once
// One run of a sampling method (the paper's or a baseline) on a mesh, as
// `ccbn sample --method` and `ccbn compare` both need it.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "optimize/capacity_optimizer.h"
#include "sampling/sampling_method.h"

namespace ccbn::cli {

struct MethodRun {
    SamplingMethod method = SamplingMethod::Ccbn;
    std::vector<Vec3> points;
    std::vector<double> weights;  ///< zeros for the baselines
    std::vector<double> targets;  ///< per-point target capacities
    std::vector<int> point_class; ///< multi-capacity classes, if any
    double seconds = 0;
    std::optional<OptimizerState> state;  ///< ccbn only
    OptimizerParams params;               ///< ccbn only
};

/// Runs `method` for setup.n points; `progress` gets one line per step.
/// \throw SolverError when the ccbn optimization fails.
MethodRun run_method(const SurfaceMesh& mesh, SamplingMethod method, const OptimizerSetup& setup,
                     const BaselineParams& baseline, const std::string& mesh_name,
                     const std::function<void(const std::string&)>& progress);

/// The progress line of an optimizer step.
std::string progress_line(const OptimizerState& state, double elapsed);

}  // namespace ccbn::cli
