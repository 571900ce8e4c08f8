#pragma once
// The sampling methods `ccbn sample --method` and `ccbn compare` offer: the
// paper's method and the baselines it is compared with (Section 5).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

enum class SamplingMethod { Ccbn, Cvt, CapCvt, Poisson, Mps, Fpo, Random };

/// \throw InputError("--method", ...) for an unknown name.
SamplingMethod parse_sampling_method(const std::string& name);
const char* to_string(SamplingMethod method);
std::vector<SamplingMethod> all_sampling_methods();

struct BaselineParams {
    int variational_iterations = 100;  ///< CVT and CapCVT L-BFGS iterations
    double capcvt_lambda = 50;         ///< CapCVT's capacity weight
};

struct BaselineRun {
    std::vector<Vec3> points;
    std::string note;  ///< what the method wants said (MPS: the count it reached, and r0)
};

/// Points of a baseline method (not Ccbn: that is CapacityOptimizer), with
/// zero weights. progress(iteration, value): CVT and CapCVT's energy, FPO's
/// smallest distance per sweep.
BaselineRun baseline_points(const SurfaceMesh& mesh, SamplingMethod method, int n, std::uint64_t seed,
                            const BaselineParams& params = {}, const std::function<void(int, double)>& progress = {});

}  // namespace ccbn
