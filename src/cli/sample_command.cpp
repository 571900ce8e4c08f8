#include "sample_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <unistd.h>

#include "cli_common.h"
#include "optimizer_options.h"
#include "io/optimizer_report.h"
#include "optimize/capacity_optimizer.h"
#include "sampling/point_classes.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/stopwatch.h"

namespace ccbn::cli {
namespace {

struct SampleArguments {
    std::string mesh, density, output, report, classes, class_shares;
    int n = 0;
    unsigned long seed = 1;
    int threads = 0;
    bool ascii = false, quiet = false;
};

/// Fails before a long run, not after it, when the output cannot be written.
void check_writable(const std::string& path, const char* option) {
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (folder.empty()) folder = ".";
    if (!std::filesystem::is_directory(folder)) throw OutputError(path, std::string("folder does not exist (") + option + ")");
    std::string probe = (folder / (".ccbn_probe_" + std::to_string(::getpid()))).string();
    FILE* f = std::fopen(probe.c_str(), "w");
    if (!f) throw OutputError(path, std::string("folder is not writable (") + option + ")");
    std::fclose(f);
    std::remove(probe.c_str());
}

void print_progress(const OptimizerState& s, double elapsed) {
    std::cerr << std::fixed << std::setprecision(2) << "[" << std::setw(7) << elapsed << "s] " << std::left
              << std::setw(13) << to_string(s.phase) << std::right << " step " << std::setw(4) << s.step
              << std::scientific << std::setprecision(2) << "  capacity rel std " << s.capacity_rel_std
              << "  max rel err " << s.capacity_max_rel_err << "  |grad_x F| " << s.position_gradient_norm << '\n'
              << std::defaultfloat;
}

int run_sample(const SampleArguments& args, const OptimizerOptions& options) {
    auto threads = limit_threads(args.threads);
    OptimizerSetup setup;
    setup.params = options.resolved();
    setup.n = args.n;
    setup.seed = args.seed;
    PointClasses classes;
    if (!args.classes.empty()) {
        if (args.n < 1) throw InputError("-n", "the number of points must be at least 1");
        classes.ratios = parse_ratio_list(args.classes, "--classes");
        classes.shares = args.class_shares.empty() ? std::vector<double>(classes.ratios.size(), 1.0)
                                                   : parse_ratio_list(args.class_shares, "--class-shares");
        if (classes.shares.size() != classes.ratios.size())
            throw InputError("--class-shares", "needs one share per class of --classes");
        setup.point_class = assign_classes(args.n, classes.shares);
        for (int c : setup.point_class) setup.target_ratio.push_back(classes.ratios[c]);
    } else if (!args.class_shares.empty()) {
        throw InputError("--class-shares", "goes with --classes");
    }
    PointFileFormat format = point_format_for(args.output, args.ascii);
    check_writable(args.output, "-o");
    if (!args.report.empty()) check_writable(args.report, "--report");
    LoadedMesh loaded = load_mesh(args.mesh, args.density);

    auto start = Clock::now();
    auto elapsed = [&] { return seconds_since(start); };
    CapacityOptimizer optimizer(loaded.mesh, setup);
    while (optimizer.step())
        if (!args.quiet) print_progress(optimizer.state(), elapsed());
    const double seconds = elapsed();
    const OptimizerState& s = optimizer.state();
    if (!args.quiet) print_progress(s, seconds);
    if (s.phase == Phase::Failed) throw SolverError(args.mesh + ": optimization failed: " + s.message);

    PointColumns columns;
    columns.doubles.push_back({"capacity", &optimizer.diagram().capacity});
    columns.doubles.push_back({"target", &optimizer.targets()});
    if (!setup.point_class.empty()) columns.ints.push_back({"class", &optimizer.point_class()});
    write_point_set(args.output, format, optimizer.points(), optimizer.weights(), columns);
    if (!args.report.empty()) {
        nlohmann::json report = ccbn::optimizer_report(s, optimizer.params(), args.n, args.mesh, args.seed, seconds);
        if (!setup.point_class.empty()) report["classes"] = {{"ratios", classes.ratios}, {"shares", classes.shares}};
        write_file_atomically(args.report, [&](std::ostream& out) { out << std::setprecision(17) << report.dump(1) << '\n'; });
    }
    if (!args.quiet)
        std::cerr << "ccbn: " << optimizer.points().size() << " points in " << seconds << " s, capacity rel std "
                  << s.capacity_rel_std << ", max rel err " << s.capacity_max_rel_err << " -> " << args.output << '\n';
    if (!s.converged) {
        std::cerr << "ccbn: warning: " << s.message << '\n';
        return 2;
    }
    return 0;
}

}  // namespace

void add_sample_command(CLI::App& app) {
    auto args = std::make_shared<SampleArguments>();
    auto options = std::make_shared<OptimizerOptions>();
    CLI::App* cmd = app.add_subcommand("sample", "Capacity-constrained blue-noise points on a mesh (Algorithm 1)");
    cmd->add_option("mesh", args->mesh, "Mesh file")->required();
    cmd->add_option("-n", args->n, "Number of points")->required();
    cmd->add_option("--seed", args->seed, "Random seed (same seed, same points)");
    cmd->add_option("--density", args->density, "Text file with one density value per mesh vertex");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    cmd->add_option("-o,--output", args->output, "Point file: .ply (binary; --ascii), .xyz or .csv")->required();
    cmd->add_option("--report", args->report, "Write a JSON report (parameters, history, timings)");
    cmd->add_option("--classes", args->classes, "Multi-capacity: capacity ratios of the classes, e.g. 1:2");
    cmd->add_option("--class-shares", args->class_shares, "Share of the points per class, e.g. 3:1 (default equal)");
    cmd->add_flag("--ascii", args->ascii, "ASCII PLY output");
    cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
    add_optimizer_options(cmd, options);
    cmd->callback([args, options] {
        int code = run_sample(*args, *options);
        if (code != 0) throw CLI::RuntimeError(code);
    });
}

}  // namespace ccbn::cli
