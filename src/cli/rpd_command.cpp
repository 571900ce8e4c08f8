#include "rpd_command.h"

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "analysis/capacity_statistics.h"
#include "cli_common.h"
#include "rpd/restricted_power_diagram.h"

namespace ccbn::cli {
namespace {

struct RpdArguments {
    std::string mesh, density, points, cells_out;
    int random = 0;
    unsigned long seed = 1;
    int threads = 0;
    bool json = false;
};

void write_capacities(std::ostream& out, const std::vector<double>& capacity) {
    out << std::setprecision(17);
    for (double m : capacity) out << m << '\n';
}

void run_rpd(const RpdArguments& args) {
    auto threads = limit_threads(args.threads);
    OutputFiles outputs;
    add_inputs(outputs, args.mesh, args.density);
    outputs.add_input(args.points);
    if (!args.cells_out.empty()) outputs.add(args.cells_out, "--cells-out");
    LoadedMesh loaded = load_mesh_with_density(args.mesh, args.density);
    PointSet sites = sites_for_run(loaded.mesh, args.points, args.random, args.seed, false);

    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(loaded.mesh, sites.points, sites.weights);
    const double mass = density_integral(loaded.mesh);
    CapacityStatistics stats = capacity_statistics(rpd.capacity, mass);
    if (!args.cells_out.empty()) {
        outputs.write(args.cells_out, [&](std::ostream& out) { write_capacities(out, rpd.capacity); });
        outputs.commit();
    }

    if (args.json) {
        nlohmann::json j = {{"n", rpd.site_count()},
                            {"mass", mass},
                            {"sum_capacity", rpd.total_capacity()},
                            {"capacity_rel_std", stats.relative_std},
                            {"capacity_max_rel_err", stats.max_relative_error},
                            {"empty_cells", stats.empty_cells},
                            {"seconds", rpd.timings.total()}};
        std::cout << std::setprecision(17) << j.dump() << '\n';
        return;
    }
    std::cout << std::setprecision(12) << "sites:            " << rpd.site_count() << '\n'
              << "mesh:             " << describe(analyze_topology(loaded.mesh)) << '\n'
              << "density integral: " << mass << '\n'
              << "sum of capacities:" << ' ' << rpd.total_capacity() << '\n'
              << std::setprecision(6) << "capacity rel std: " << stats.relative_std << '\n'
              << "max rel error:    " << stats.max_relative_error << '\n'
              << "empty cells:      " << stats.empty_cells << '\n'
              << "time:             " << rpd.timings.total() * 1e3 << " ms\n";
}

}  // namespace

void add_rpd_command(CLI::App& app) {
    auto args = std::make_shared<RpdArguments>();
    CLI::App* cmd = app.add_subcommand("rpd", "Restricted power diagram of weighted points on a mesh");
    cmd->add_option("mesh", args->mesh, "Mesh file (.off .obj .ply .stl)")->required();
    cmd->add_option("--points", args->points, "Sites: PLY (x y z [weight]) or text lines 'x y z [w]'");
    cmd->add_option("--random", args->random, "Use N random sites on the surface instead")->check(point_count_check());
    cmd->add_option("--seed", args->seed, "Seed for --random");
    cmd->add_option("--density", args->density, kDensityHelp);
    cmd->add_option("--cells-out", args->cells_out, "Write one capacity per line, in input order");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    cmd->add_flag("--json", args->json, "Print one JSON object");
    cmd->callback([args] { run_rpd(*args); });
}

}  // namespace ccbn::cli
