#include "sample_command.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "analysis/point_set_analysis.h"
#include "cli_common.h"
#include "features/feature_snapping.h"
#include "io/analysis_report.h"
#include "io/optimizer_report.h"
#include "method_run.h"
#include "optimizer_options.h"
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

/// The targets of --classes / --class-shares, or none.
PointClasses classes_from(const SampleArguments& args, OptimizerSetup& setup) {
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
    return classes;
}

nlohmann::json run_report(const MethodRun& run, const SampleArguments& args, const PointSetAnalysis& analysis,
                          const SurfaceMesh& mesh, const FeatureCurves& features) {
    nlohmann::json report =
        run.state ? optimizer_report(*run.state, run.params, args.n, args.mesh, args.seed, run.seconds)
                  : nlohmann::json{
                        {"mesh", args.mesh}, {"n", args.n}, {"seed", args.seed}, {"timings", {{"total", run.seconds}}}};
    report["method"] = to_string(run.method);
    auto [lo, hi] = std::minmax_element(mesh.density.begin(), mesh.density.end());
    report["density"] = {{"mode", args.density.empty() ? "as loaded" : args.density}, {"min", *lo}, {"max", *hi}};
    if (run.state && run.state->feature_points > 0) {
        const double spacing = hexagonal_spacing(surface_area(mesh), static_cast<int>(run.points.size()));
        report["features"] = {{"curves", features.curves.size()},
                              {"corners", features.corners.size()},
                              {"feature_points", run.state->feature_points},
                              {"corner_points", run.state->corner_points},
                              {"largest_gap_over_spacing", largest_feature_gap(mesh, features, run.points, spacing)}};
    }
    report["analysis"] = analysis_json(analysis);
    return report;
}

int run_sample(const SampleArguments& args, const OptimizerOptions& options) {
    auto threads = limit_threads(args.threads);
    const SamplingMethod method = parse_sampling_method(args.method);
    OptimizerSetup setup;
    setup.params = options.resolved();
    setup.n = args.n;
    setup.seed = args.seed;
    PointClasses classes = classes_from(args, setup);
    const PointFileFormat format = point_format_for(args.output, args.ascii);
    OutputFiles outputs;
    add_inputs(outputs, args.mesh, args.density, args.features);
    outputs.add(args.output, "-o");
    if (!args.report.empty()) outputs.add(args.report, "--report");
    LoadedMesh loaded = load_mesh_with_density(args.mesh, args.density);
    auto features = std::make_shared<const FeatureCurves>(feature_curves_for(loaded.mesh, args.features));
    if (!features->empty()) {
        if (method != SamplingMethod::Ccbn) throw InputError("--features", "needs --method ccbn");
        setup.features = features;
    }

    auto print = [&](const std::string& line) {
        if (!args.quiet) std::cerr << line << '\n';
    };
    // The first Ctrl-C ends the optimization with its best state, which is written.
    std::optional<GracefulStop> graceful;
    graceful.emplace();
    MethodRun run = run_method(loaded.mesh, method, setup, BaselineParams{}, args.mesh, print);
    graceful.reset();  // from here on, a signal ends the process (and removes the temporaries)
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(loaded.mesh, run.points, run.weights);
    PointColumns columns;
    columns.doubles.push_back({"capacity", &rpd.capacity});
    columns.doubles.push_back({"target", &run.targets});
    if (!run.point_class.empty()) columns.ints.push_back({"class", &run.point_class});
    outputs.write(args.output,
                  [&](std::ostream& out) { write_point_set(out, format, run.points, run.weights, columns); });

    const PointSetAnalysis analysis = analyze_point_set(loaded.mesh, run.points, rpd, run.targets);
    if (!args.report.empty()) {
        nlohmann::json report = run_report(run, args, analysis, loaded.mesh, *features);
        if (!run.point_class.empty()) report["classes"] = {{"ratios", classes.ratios}, {"shares", classes.shares}};
        outputs.write(args.report, [&](std::ostream& out) { out << std::setprecision(17) << report.dump(1) << '\n'; });
    }
    outputs.commit();
    std::ostringstream summary;
    summary << std::setprecision(3) << "ccbn: " << run.points.size() << " " << to_string(method) << " points in "
            << run.seconds << " s, capacity rel std " << analysis.capacity.relative_std << ", max rel err "
            << analysis.capacity.max_relative_error << ", valence-6 share " << analysis.valence.share(6) << " -> "
            << args.output;
    print(summary.str());
    if (run.state && !run.state->converged) {
        std::cerr << "ccbn: warning: " << run.state->message << '\n';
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
