#include "sample_command.h"

#include <iomanip>
#include <iostream>
#include <optional>

#include "analysis/point_set_analysis.h"
#include "cli_common.h"
#include "io/sample_output.h"
#include "optimizer_options.h"
#include "run_messages.h"
#include "sampling/point_classes.h"
#include "util/errors.h"
#include "util/interruption.h"
#include "util/output_files.h"

namespace ccbn::cli {
namespace {

struct SampleArguments {
    std::string mesh, density, output, report, classes, class_shares, method = "ccbn", features = "none";
    int n = 0;
    unsigned long seed = 1;
    int threads = 0;
    bool ascii = false, quiet = false;
};

/// The classes of --classes / --class-shares, or none.
PointClasses classes_from(const SampleArguments& args) {
    PointClasses classes;
    if (!args.classes.empty()) {
        classes.ratios = parse_ratio_list(args.classes, "--classes");
        classes.shares = args.class_shares.empty() ? std::vector<double>(classes.ratios.size(), 1.0)
                                                   : parse_ratio_list(args.class_shares, "--class-shares");
    } else if (!args.class_shares.empty()) {
        throw InputError("--class-shares", "goes with --classes");
    }
    return classes;
}

/// The progress lines, and the first Ctrl-C as a stop with the best state.
SampleProgress cli_progress(bool quiet) {
    return [quiet](const SampleStep& step) -> std::optional<std::string> {
        if (!quiet) std::cerr << progress_line(step) << '\n';
        if (stop_requested()) return std::string("interrupted by ") + stop_signal_name();
        return std::nullopt;
    };
}

int run_sample(const SampleArguments& args, const OptimizerOptions& options) {
    auto threads = limit_threads(args.threads);
    SampleRequest request;
    request.method = parse_sampling_method(args.method);
    request.params = options.resolved();
    request.n = args.n;
    request.seed = args.seed;
    request.classes = classes_from(args);
    const PointFileFormat format = point_format_for(args.output, args.ascii);
    OutputFiles outputs;
    add_inputs(outputs, args.mesh, args.density, args.features);
    outputs.add(args.output, "-o");
    if (!args.report.empty()) outputs.add(args.report, "--report");
    LoadedMesh loaded = load_mesh_with_density(args.mesh, args.density);
    request.features = std::make_shared<const FeatureCurves>(feature_curves_for(loaded.mesh, args.features));

    // The first Ctrl-C ends the optimization with its best state, which is written.
    std::optional<GracefulStop> graceful;
    graceful.emplace();
    const SampleResult result = sample_surface(loaded.mesh, request, cli_progress(args.quiet));
    graceful.reset();  // from here on, a signal ends the process (and removes the temporaries)

    outputs.write(args.output, [&](std::ostream& out) { write_sample_points(out, format, sample_table(result)); });
    const PointSetAnalysis analysis = analyze_point_set(loaded.mesh, result.points, result.diagram, result.targets);
    if (!args.report.empty()) {
        const nlohmann::json report = sample_report(request, result, loaded.mesh, analysis, args.mesh, args.density);
        outputs.write(args.report, [&](std::ostream& out) { out << std::setprecision(17) << report.dump(1) << '\n'; });
    }
    outputs.commit();
    if (!args.quiet) std::cerr << summary_line(result, analysis, args.output) << '\n';
    if (!result.converged) {
        std::cerr << "ccbn: warning: " << result.message << '\n';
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
    cmd->add_option("--method", args->method, "ccbn (the paper's), cvt, capcvt, poisson or random");
    cmd->add_option(
        "--features", args->features,
        "Sharp features: auto[:ANGLE] (dihedral angle, default 60 degrees), a file of vertex index pairs, or none");
    cmd->add_option("--density", args->density, kDensityHelp);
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
