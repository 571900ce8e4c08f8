#include "sampling/sampling_method.h"

#include <stdexcept>

#include "optimize/variational_sampler.h"
#include <cstdio>

#include "sampling/farthest_point_optimization.h"
#include "sampling/maximal_poisson_disk.h"
#include "sampling/random_surface_points.h"
#include "sampling/sample_elimination.h"
#include "util/errors.h"

namespace ccbn {

SamplingMethod parse_sampling_method(const std::string& name) {
    for (SamplingMethod m : all_sampling_methods())
        if (name == to_string(m)) return m;
    throw InputError("--method", "unknown method '" + name + "' (ccbn, cvt, capcvt, poisson, mps, fpo or random)");
}

const char* to_string(SamplingMethod method) {
    switch (method) {
        case SamplingMethod::Ccbn: return "ccbn";
        case SamplingMethod::Cvt: return "cvt";
        case SamplingMethod::CapCvt: return "capcvt";
        case SamplingMethod::Poisson: return "poisson";
        case SamplingMethod::Mps: return "mps";
        case SamplingMethod::Fpo: return "fpo";
        case SamplingMethod::Random: return "random";
    }
    return "?";
}

std::vector<SamplingMethod> all_sampling_methods() {
    return {SamplingMethod::Ccbn, SamplingMethod::Mps, SamplingMethod::Fpo,   SamplingMethod::Cvt,
            SamplingMethod::CapCvt, SamplingMethod::Poisson, SamplingMethod::Random};
}

BaselineRun baseline_points(const SurfaceMesh& mesh, SamplingMethod method, int n, std::uint64_t seed,
                            const BaselineParams& params, const std::function<void(int, double)>& progress) {
    switch (method) {
        case SamplingMethod::Random: return {random_surface_points(mesh, n, seed), ""};
        case SamplingMethod::Poisson: return {poisson_disk_points(mesh, n, seed), ""};
        case SamplingMethod::Cvt:
        case SamplingMethod::CapCvt: {
            VariationalParams vp;
            vp.iterations = params.variational_iterations;
            vp.capacity_weight = method == SamplingMethod::CapCvt ? params.capcvt_lambda : 0;
            return {optimize_variational(mesh, random_surface_points(mesh, n, seed), vp, progress).points, ""};
        }
        case SamplingMethod::Mps: {
            const MpsCount mps = maximal_poisson_disk_count(mesh, n, seed);
            BaselineRun run;
            for (const DiskSample& s : mps.samples) run.points.push_back(s.position);
            if (!mps.exact) {
                char note[200];
                std::snprintf(note, sizeof note,
                              "maximal Poisson-disk sampling gave %zu points for the %d asked (closest of %d radii; r0 = %.6g)",
                              run.points.size(), n, mps.runs, mps.r0);
                run.note = note;
            }
            return run;
        }
        case SamplingMethod::Fpo:
            return {farthest_point_optimization(mesh, random_surface_points(mesh, n, seed), FpoParams{}, progress).points,
                    ""};
        case SamplingMethod::Ccbn: break;
    }
    throw std::logic_error("baseline_points: ccbn runs through CapacityOptimizer");
}

}  // namespace ccbn
