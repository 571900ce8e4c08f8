#include "bench_command.h"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <tbb/info.h>

#include "cli_common.h"
#include "optimize/capacity_optimizer.h"
#include "optimizer_options.h"
#include "rpd/restricted_power_diagram.h"
#include "util/errors.h"
#include "util/stopwatch.h"

namespace ccbn::cli {
namespace {

struct BenchRpdArguments {
    std::string mesh, points;
    int random = 10000;
    unsigned long seed = 1;
    int threads = 0;
    int runs = 7;
    int neighbours = RpdOptions{}.site_neighbours;
    std::string search = "auto";
    bool json = false;
};

void run_bench_rpd(const BenchRpdArguments& args) {
    auto threads = limit_threads(args.threads);
    LoadedMesh loaded = load_mesh(args.mesh);
    PointSet sites = sites_for_run(loaded.mesh, args.points, args.points.empty() ? args.random : 0, args.seed, true);
    if (args.runs < 1) throw InputError("--runs", "must be at least 1");

    RpdOptions options;
    options.site_neighbours = args.neighbours;
    if (args.search == "lifted") options.search = NeighbourSearch::LiftedKnn;
    else if (args.search == "rt") options.search = NeighbourSearch::RegularTriangulation;
    else if (args.search == "tree") options.search = NeighbourSearch::PowerTree;
    else if (args.search != "auto") throw InputError("--search", "expected auto, lifted, rt or tree");
    std::vector<double> total, hoods, clipping, reduction;
    int fallbacks = 0;
    for (int run = 0; run < args.runs; ++run) {
        RestrictedPowerDiagram rpd = compute_restricted_power_diagram(loaded.mesh, sites.points, sites.weights, options);
        total.push_back(rpd.timings.total());
        hoods.push_back(rpd.timings.neighbourhoods);
        clipping.push_back(rpd.timings.clipping);
        reduction.push_back(rpd.timings.reduction);
        fallbacks = rpd.certificate_fallbacks;
    }
    int used_threads = args.threads > 0 ? args.threads : tbb::info::default_concurrency();
    nlohmann::json j = {{"mesh", args.mesh},
                        {"triangles", loaded.mesh.triangle_count()},
                        {"n", sites.points.size()},
                        {"threads", used_threads},
                        {"runs", args.runs},
                        {"median_ms", median(total) * 1e3},
                        {"neighbourhoods_ms", median(hoods) * 1e3},
                        {"clipping_ms", median(clipping) * 1e3},
                        {"reduction_ms", median(reduction) * 1e3},
                        {"certificate_fallbacks", fallbacks},
                        {"peak_memory_mib", peak_memory_mib()}};
    if (args.json) {
        std::cout << j.dump() << '\n';
        return;
    }
    std::cout << std::fixed << std::setprecision(2) << "rpd  " << args.mesh << "  n=" << sites.points.size()
              << "  threads=" << used_threads << "  runs=" << args.runs << '\n'
              << "  median " << median(total) * 1e3 << " ms  (neighbourhoods " << median(hoods) * 1e3
              << " ms, clipping " << median(clipping) * 1e3 << " ms, reduction " << median(reduction) * 1e3
              << " ms)\n"
              << "  certificate fallbacks " << fallbacks << " triangles, peak memory " << peak_memory_mib()
              << " MiB\n";
}

struct BenchSampleArguments {
    std::string mesh;
    int n = 10000;
    unsigned long seed = 1;
    int threads = 0;
    int runs = 3;
    bool json = false;
};

struct SampleRun {
    double seconds;
    OptimizerState state;
};

SampleRun run_optimizer(const std::shared_ptr<const SurfaceMesh>& mesh, const OptimizerSetup& setup) {
    auto start = Clock::now();
    CapacityOptimizer optimizer(mesh, setup);
    while (optimizer.step()) {
    }
    return {seconds_since(start), optimizer.state()};
}

void run_bench_sample(const BenchSampleArguments& args, const OptimizerOptions& options) {
    auto threads = limit_threads(args.threads);
    auto mesh = std::make_shared<const SurfaceMesh>(load_mesh(args.mesh).mesh);
    if (args.runs < 1) throw InputError("--runs", "must be at least 1");
    OptimizerSetup full;
    full.n = args.n;
    full.seed = args.seed;
    full.params = options.resolved();
    // The weight optimization alone: Newton from the random points to the tolerance.
    OptimizerSetup weights_only = full;
    weights_only.params.init_lloyd_iterations = 0;
    weights_only.params.max_vertex_iterations = 0;
    weights_only.params.max_outer_iterations = 1;
    weights_only.params.noise_sigma = 0;  // the randomness improvement would start a second loop

    std::vector<double> full_seconds, weight_seconds;
    SampleRun last_full{}, last_weights{};
    for (int run = 0; run < args.runs; ++run) {
        last_weights = run_optimizer(mesh, weights_only);
        weight_seconds.push_back(last_weights.seconds);
        last_full = run_optimizer(mesh, full);
        full_seconds.push_back(last_full.seconds);
    }
    const OptimizerState& s = last_full.state;
    int worst_phase = 0;
    for (int k : s.newton_per_weight_phase) worst_phase = std::max(worst_phase, k);
    int used_threads = args.threads > 0 ? args.threads : tbb::info::default_concurrency();
    nlohmann::json j = {{"mesh", args.mesh},
                        {"n", args.n},
                        {"threads", used_threads},
                        {"runs", args.runs},
                        {"sample_median_s", median(full_seconds)},
                        {"weights_only_median_s", median(weight_seconds)},
                        {"weights_only_newton_iterations", last_weights.state.weight_iterations + last_weights.state.final_weight_iterations},
                        {"weights_only_capacity_rel_std", last_weights.state.capacity_rel_std},
                        {"weights_only_rpd_evaluations", last_weights.state.rpd_evaluations},
                        {"weights_only_line_search_halvings", last_weights.state.line_search_halvings},
                        {"rpd_evaluations", s.rpd_evaluations},
                        {"capacity_rel_std", s.capacity_rel_std},
                        {"capacity_max_rel_err", s.capacity_max_rel_err},
                        {"converged", s.converged},
                        {"newton_per_weight_phase", s.newton_per_weight_phase},
                        {"max_newton_per_weight_phase", worst_phase},
                        {"final_weight_iterations", s.final_weight_iterations},
                        {"vertex_iterations", s.vertex_iterations},
                        {"rpd_s", s.timings.rpd},
                        {"linear_solve_s", s.timings.linear_solve},
                        {"projection_s", s.timings.projection},
                        {"peak_memory_mib", peak_memory_mib()}};
    if (args.json) {
        std::cout << j.dump() << '\n';
        return;
    }
    std::cout << std::setprecision(3) << "sample  " << args.mesh << "  n=" << args.n << "  threads=" << used_threads
              << "  runs=" << args.runs << '\n'
              << "  ccbn sample (Algorithm 1 + final weights): median " << median(full_seconds) << " s"
              << "  (rpd " << s.timings.rpd << " s, solves " << s.timings.linear_solve << " s, projection "
              << s.timings.projection << " s)\n"
              << "  capacity rel std " << s.capacity_rel_std << ", max rel err " << s.capacity_max_rel_err
              << ", Newton per weight phase " << j["newton_per_weight_phase"].dump() << ", final "
              << s.final_weight_iterations << ", vertex iterations " << s.vertex_iterations << '\n'
              << "  weights alone from random points: median " << median(weight_seconds) << " s to rel std "
              << last_weights.state.capacity_rel_std << " in " << j["weights_only_newton_iterations"] << " Newton iterations\n"
              << "  peak memory " << peak_memory_mib() << " MiB\n";
}

}  // namespace

void add_bench_command(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "Benchmarks (medians of several runs)");
    bench->require_subcommand(1);
    auto args = std::make_shared<BenchRpdArguments>();
    CLI::App* rpd = bench->add_subcommand("rpd", "Time one restricted power diagram");
    rpd->add_option("mesh", args->mesh, "Mesh file")->required();
    rpd->add_option("--random", args->random, "Number of random sites (random small weights)")->check(point_count_check());
    rpd->add_option("--points", args->points, "Sites from a file instead (e.g. the output of ccbn sample, with its weights)");
    rpd->add_option("--seed", args->seed, "Seed");
    rpd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    rpd->add_option("--runs", args->runs, "Number of timed runs");
    rpd->add_option("--neighbours", args->neighbours, "k of the per-site 4D neighbourhoods");
    rpd->add_option("--search", args->search, "Neighbour search: auto, lifted (k-NN), rt (regular triangulation) or tree (power kd-tree)");
    rpd->add_flag("--json", args->json, "Print one JSON object");
    rpd->callback([args] { run_bench_rpd(*args); });

    auto sample_args = std::make_shared<BenchSampleArguments>();
    auto options = std::make_shared<OptimizerOptions>();
    CLI::App* sample = bench->add_subcommand("sample", "Time ccbn sample and the weight optimization alone");
    sample->add_option("mesh", sample_args->mesh, "Mesh file")->required();
    sample->add_option("-n", sample_args->n, "Number of points")->check(point_count_check());
    sample->add_option("--seed", sample_args->seed, "Seed");
    sample->add_option("--threads", sample_args->threads, "Worker threads (0: all cores)");
    sample->add_option("--runs", sample_args->runs, "Number of timed runs");
    sample->add_flag("--json", sample_args->json, "Print one JSON object");
    add_optimizer_options(sample, *options);
    sample->callback([sample_args, options] { run_bench_sample(*sample_args, *options); });
}

}  // namespace ccbn::cli
