#include "sampling/surface_sampling.h"

#include <cmath>

#include "sampling/surface_location.h"
#include "spatial/surface_projector.h"
#include "util/errors.h"
#include "util/stopwatch.h"

namespace ccbn {
namespace {

OptimizerSetup optimizer_setup(const SampleRequest& request) {
    OptimizerSetup setup;
    setup.n = request.n;
    setup.seed = request.seed;
    setup.params = request.params;
    if (!request.classes.ratios.empty()) {
        const PointClasses classes = point_classes(request.classes.ratios, request.classes.shares, "--class-shares");
        setup.point_class = assign_classes(request.n, classes.shares);
        for (int c : setup.point_class) setup.target_ratio.push_back(request.classes.ratios[c]);
    }
    if (request.features && !request.features->empty()) setup.features = request.features;
    setup.initial_points = request.initial_points;
    setup.initial_weights = request.initial_weights;
    setup.pinned = request.pinned;
    setup.resume = request.resume;
    return setup;
}

void run_optimizer(const SurfaceMesh& mesh, const SampleRequest& request, const SampleProgress& progress,
                   SampleResult& result) {
    const auto start = Clock::now();
    CapacityOptimizer optimizer(mesh, optimizer_setup(request));
    while (optimizer.step()) {
        if (!progress) continue;
        const OptimizerState& s = optimizer.state();
        if (auto stop = progress({to_string(s.phase), s.step, s.capacity_rel_std, seconds_since(start), &s}))
            optimizer.stop(*stop);
    }
    result.seconds = seconds_since(start);
    const OptimizerState& s = optimizer.state();
    if (progress) progress({to_string(s.phase), s.step, s.capacity_rel_std, result.seconds, &s});
    if (s.phase == Phase::Failed) throw SolverError("optimization failed: " + s.message);
    result.points = optimizer.points();
    result.face = optimizer.point_triangles();
    result.weights = optimizer.weights();
    result.targets = optimizer.targets();
    result.point_class = optimizer.point_class();
    result.diagram = optimizer.diagram();
    result.converged = s.converged;
    result.message = s.message;
    result.state = s;
}

void run_baseline(const SurfaceMesh& mesh, const SampleRequest& request, const SampleProgress& progress,
                  SampleResult& result) {
    if (!request.classes.ratios.empty())
        throw InputError("--classes", std::string("needs --method ccbn, not ") + to_string(request.method));
    if (request.features && !request.features->empty()) throw InputError("--features", "needs --method ccbn");
    const auto start = Clock::now();
    BaselineRun run = baseline_points(mesh, request.method, request.n, request.seed, request.baseline,
                                      [&](int iteration, double) {
                                          if (!progress) return;
                                          if (auto stop = progress({to_string(request.method), iteration, NAN,
                                                                    seconds_since(start), nullptr}))
                                              throw CancelledError(*stop);
                                      });
    result.points = std::move(run.points);
    result.message = run.note;
    result.seconds = seconds_since(start);
    const std::vector<SurfacePoint> located = SurfaceProjector(mesh).closest_all(result.points);
    for (const SurfacePoint& p : located) result.face.push_back(p.triangle);
    result.weights.assign(result.points.size(), 0.0);
    result.targets.assign(result.points.size(), density_integral(mesh) / result.points.size());
    result.diagram = compute_restricted_power_diagram(mesh, result.points, result.weights);
}

}  // namespace

SampleResult sample_surface(const SurfaceMesh& mesh, const SampleRequest& request, const SampleProgress& progress) {
    validate_point_count(mesh, request.n);
    validate(request.params);
    if (request.method != SamplingMethod::Ccbn && !request.initial_points.empty())
        throw InputError("--method", "only ccbn starts from given points and weights");
    SampleResult result;
    result.method = request.method;
    if (request.method == SamplingMethod::Ccbn) run_optimizer(mesh, request, progress, result);
    else run_baseline(mesh, request, progress, result);
    result.barycentric = barycentric_coordinates(mesh, result.face, result.points);
    return result;
}

}  // namespace ccbn
