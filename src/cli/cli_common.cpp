#include "cli_common.h"

#include <sys/resource.h>

#include <algorithm>
#include <iostream>
#include <random>

#include "density/density_field.h"
#include "optimize/capacity_optimizer.h"
#include "sampling/random_surface_points.h"
#include "util/errors.h"

namespace ccbn::cli {

CLI::Validator point_count_check() {
    return CLI::Validator([](std::string& text) { return point_count_text_problem(text); }, "");
}

LoadedMesh load_mesh_with_density(const std::string& path, const std::string& density) {
    std::string note;
    LoadedMesh loaded = ccbn::load_mesh_with_density(path, parse_density_spec(density), note);
    if (!note.empty()) std::cerr << "ccbn: note: " << path << ": " << note << '\n';
    return loaded;
}

void add_inputs(OutputFiles& outputs, const std::string& mesh, const std::string& density,
                const std::string& features) {
    outputs.add_input(mesh);
    const DensitySpec spec = parse_density_spec(density);
    if (spec.mode == DensityMode::File) outputs.add_input(spec.file);
    if (!features.empty() && features != "none" && features.rfind("auto", 0) != 0) outputs.add_input(features);
}

std::unique_ptr<tbb::global_control> limit_threads(int threads) {
    if (threads < 0) throw InputError("--threads", "must be 0 (all cores) or positive");
    if (threads == 0) return nullptr;
    return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
}

PointSet sites_for_run(const SurfaceMesh& mesh, const std::string& points_path, int random, unsigned long seed,
                       bool random_weights) {
    if (!points_path.empty()) return read_point_set(points_path);
    if (random < 1) throw InputError("--random", "give --points FILE or --random N with N >= 1");
    PointSet set;
    set.points = random_surface_points(mesh, random, seed);
    set.weights.assign(random, 0.0);
    if (random_weights) {
        std::mt19937_64 engine(seed ^ 0x9e3779b97f4a7c15ULL);
        double cell_area = surface_area(mesh) / random;
        for (double& w : set.weights) w = ((engine() >> 11) * 0x1.0p-53 - 0.5) * 0.2 * cell_area;
        set.has_weights = true;
    }
    return set;
}

double peak_memory_mib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;
}

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    size_t mid = values.size() / 2;
    return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

}  // namespace ccbn::cli
