#include "bench_command.h"

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <tbb/info.h>

#include "cli_common.h"
#include "rpd/restricted_power_diagram.h"
#include "util/errors.h"

namespace ccbn::cli {
namespace {

struct BenchRpdArguments {
    std::string mesh;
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
    PointSet sites = sites_for_run(loaded.mesh, "", args.random, args.seed, true);
    if (args.runs < 1) throw InputError("--runs", "must be at least 1");

    RpdOptions options;
    options.site_neighbours = args.neighbours;
    if (args.search == "lifted") options.search = NeighbourSearch::LiftedKnn;
    else if (args.search == "rt") options.search = NeighbourSearch::RegularTriangulation;
    else if (args.search != "auto") throw InputError("--search", "expected auto, lifted or rt");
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
                        {"n", args.random},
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
    std::cout << std::fixed << std::setprecision(2) << "rpd  " << args.mesh << "  n=" << args.random
              << "  threads=" << used_threads << "  runs=" << args.runs << '\n'
              << "  median " << median(total) * 1e3 << " ms  (neighbourhoods " << median(hoods) * 1e3
              << " ms, clipping " << median(clipping) * 1e3 << " ms, reduction " << median(reduction) * 1e3
              << " ms)\n"
              << "  certificate fallbacks " << fallbacks << " triangles, peak memory " << peak_memory_mib()
              << " MiB\n";
}

}  // namespace

void add_bench_command(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "Benchmarks (medians of several runs)");
    bench->require_subcommand(1);
    auto args = std::make_shared<BenchRpdArguments>();
    CLI::App* rpd = bench->add_subcommand("rpd", "Time one restricted power diagram");
    rpd->add_option("mesh", args->mesh, "Mesh file")->required();
    rpd->add_option("--random", args->random, "Number of random sites (random small weights)");
    rpd->add_option("--seed", args->seed, "Seed");
    rpd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    rpd->add_option("--runs", args->runs, "Number of timed runs");
    rpd->add_option("--neighbours", args->neighbours, "k of the per-site 4D neighbourhoods");
    rpd->add_option("--search", args->search, "Neighbour search: auto, lifted (k-NN) or rt (regular triangulation)");
    rpd->add_flag("--json", args->json, "Print one JSON object");
    rpd->callback([args] { run_bench_rpd(*args); });
}

}  // namespace ccbn::cli
