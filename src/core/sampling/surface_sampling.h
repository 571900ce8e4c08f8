#pragma once
// One sampling run on a mesh, the way `ccbn sample`, `ccbn compare`, `ccbn
// batch` and the Python module all do it, so that they give the same points
// for the same seed: the method, classes, features and parameters in; the
// points with their faces, barycentric coordinates, weights, capacities and
// targets out.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "features/feature_curves.h"
#include "optimize/capacity_optimizer.h"
#include "sampling/point_classes.h"
#include "sampling/sampling_method.h"

namespace ccbn {

struct SampleRequest {
    int n = 0;
    std::uint64_t seed = 1;
    SamplingMethod method = SamplingMethod::Ccbn;
    OptimizerParams params;
    PointClasses classes;  ///< multi-capacity; no ratios: one class
    std::shared_ptr<const FeatureCurves> features;  ///< null or empty: none
    BaselineParams baseline;
    /// Method ccbn only, optional: where the run starts (a saved session),
    /// with one weight per point (a warm start) and pins (none if empty).
    std::vector<Vec3> initial_points;
    std::vector<double> initial_weights;
    std::vector<char> pinned;
    std::optional<RunProgress> resume;  ///< with initial_weights: the phase the run goes on in
};

/// What a progress callback sees after each step (an optimizer step, or an
/// iteration of CVT and CapCVT).
struct SampleStep {
    const char* phase;
    int step = 0;
    double capacity_rel_std = 0;  ///< NaN where the method does not track it
    double elapsed = 0;           ///< seconds since the run started
    const OptimizerState* state = nullptr;  ///< the optimizer's, for method ccbn
};

/// Returns nothing to go on, or the reason to stop. A stopped ccbn run keeps
/// its best state; a baseline has none and throws CancelledError.
using SampleProgress = std::function<std::optional<std::string>(const SampleStep&)>;

struct SampleResult {
    SamplingMethod method = SamplingMethod::Ccbn;
    std::vector<Vec3> points;
    std::vector<int> face;          ///< the mesh triangle each point lies on
    std::vector<Vec3> barycentric;  ///< of the point in its face: p = l0 a + l1 b + l2 c
    std::vector<double> weights;    ///< zeros for the baselines
    std::vector<double> targets;    ///< target capacity of each point
    std::vector<int> point_class;   ///< empty without classes
    RestrictedPowerDiagram diagram;  ///< of points and weights: diagram.capacity
    double seconds = 0;
    /// ccbn: the final weight phase reached the tolerance; baselines: they ran to their end.
    bool converged = true;
    std::string message;                  ///< why the run stopped short, if it did
    std::optional<OptimizerState> state;  ///< ccbn only
};

/// \throw InputError for a bad request (n out of range, classes or features
///        with a baseline), SolverError if the optimization cannot produce
///        any state, CancelledError if progress stops a baseline.
SampleResult sample_surface(const SurfaceMesh& mesh, const SampleRequest& request,
                            const SampleProgress& progress = {});

}  // namespace ccbn
