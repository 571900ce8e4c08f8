#include "method_run.h"

#include <iomanip>
#include <sstream>

#include "util/errors.h"
#include "util/interruption.h"
#include "util/stopwatch.h"

namespace ccbn::cli {

std::string progress_line(const OptimizerState& s, double elapsed) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << "[" << std::setw(7) << elapsed << "s] " << std::left << std::setw(13)
         << to_string(s.phase) << std::right << " step " << std::setw(4) << s.step << std::scientific
         << std::setprecision(2) << "  capacity rel std " << s.capacity_rel_std << "  max rel err "
         << s.capacity_max_rel_err << "  |grad_x F| " << s.position_gradient_norm;
    return line.str();
}

MethodRun run_method(const SurfaceMesh& mesh, SamplingMethod method, const OptimizerSetup& setup,
                     const BaselineParams& baseline, const std::string& mesh_name,
                     const std::function<void(const std::string&)>& progress) {
    MethodRun run;
    run.method = method;
    auto start = Clock::now();
    if (method == SamplingMethod::Ccbn) {
        CapacityOptimizer optimizer(mesh, setup);
        while (optimizer.step()) {
            if (progress) progress(progress_line(optimizer.state(), seconds_since(start)));
            if (stop_requested()) optimizer.stop(std::string("interrupted by ") + stop_signal_name());
        }
        run.seconds = seconds_since(start);
        if (progress) progress(progress_line(optimizer.state(), run.seconds));
        if (optimizer.state().phase == Phase::Failed)
            throw SolverError(mesh_name + ": optimization failed: " + optimizer.state().message);
        run.points = optimizer.points();
        run.weights = optimizer.weights();
        run.targets = optimizer.targets();
        run.point_class = optimizer.point_class();
        run.state = optimizer.state();
        run.params = optimizer.params();
        return run;
    }
    if (!setup.point_class.empty()) throw InputError("--classes", std::string("needs --method ccbn, not ") + to_string(method));
    validate_point_count(mesh, setup.n);
    run.points = baseline_points(mesh, method, setup.n, setup.seed, baseline, [&](int iteration, double energy) {
        if (!progress) return;
        std::ostringstream line;
        line << std::fixed << std::setprecision(2) << "[" << std::setw(7) << seconds_since(start) << "s] "
             << to_string(method) << " iteration " << iteration << std::scientific << "  energy " << energy;
        progress(line.str());
    });
    run.seconds = seconds_since(start);
    run.weights.assign(run.points.size(), 0.0);
    run.targets.assign(run.points.size(), density_integral(mesh) / run.points.size());
    return run;
}

}  // namespace ccbn::cli
