#include "sampling/sampling_method.h"

#include <stdexcept>

#include "optimize/variational_sampler.h"
#include "sampling/random_surface_points.h"
#include "sampling/sample_elimination.h"
#include "util/errors.h"

namespace ccbn {

SamplingMethod parse_sampling_method(const std::string& name) {
    for (SamplingMethod m : all_sampling_methods())
        if (name == to_string(m)) return m;
    throw InputError("--method", "unknown method '" + name + "' (ccbn, cvt, capcvt, poisson or random)");
}

const char* to_string(SamplingMethod method) {
    switch (method) {
        case SamplingMethod::Ccbn: return "ccbn";
        case SamplingMethod::Cvt: return "cvt";
        case SamplingMethod::CapCvt: return "capcvt";
        case SamplingMethod::Poisson: return "poisson";
        case SamplingMethod::Random: return "random";
    }
    return "?";
}

std::vector<SamplingMethod> all_sampling_methods() {
    return {SamplingMethod::Ccbn, SamplingMethod::Cvt, SamplingMethod::CapCvt, SamplingMethod::Poisson,
            SamplingMethod::Random};
}

std::vector<Vec3> baseline_points(const SurfaceMesh& mesh, SamplingMethod method, int n, std::uint64_t seed,
                                  const BaselineParams& params, const std::function<void(int, double)>& progress) {
    switch (method) {
        case SamplingMethod::Random: return random_surface_points(mesh, n, seed);
        case SamplingMethod::Poisson: return poisson_disk_points(mesh, n, seed);
        case SamplingMethod::Cvt:
        case SamplingMethod::CapCvt: {
            VariationalParams vp;
            vp.iterations = params.variational_iterations;
            vp.capacity_weight = method == SamplingMethod::CapCvt ? params.capcvt_lambda : 0;
            return optimize_variational(mesh, random_surface_points(mesh, n, seed), vp, progress).points;
        }
        case SamplingMethod::Ccbn: break;
    }
    throw std::logic_error("baseline_points: ccbn runs through CapacityOptimizer");
}

}  // namespace ccbn
