#include "sample_job.h"

#include <iomanip>
#include <iostream>
#include <optional>

#include "cli_common.h"
#include "io/sample_output.h"
#include "run_messages.h"
#include "sampling/point_classes.h"
#include "util/errors.h"
#include "util/interruption.h"
#include "optimize/optimizer_param_table.h"
#include "util/output_files.h"

namespace ccbn::cli {
namespace {

PointClasses classes_from(const SampleOptions& o) {
    return point_classes(o.classes.empty() ? std::vector<double>() : parse_ratio_list(o.classes, "--classes"),
                         o.class_shares.empty() ? std::vector<double>() : parse_ratio_list(o.class_shares, "--class-shares"),
                         "--class-shares");
}

/// The session's density on the mesh, and its points, weights and pins as
/// where the run starts.
void start_from_session(const Session& session, const std::string& path, SurfaceMesh& mesh, SampleRequest& request) {
    if (!session.density.empty()) {
        if (static_cast<int>(session.density.size()) != mesh.vertex_count())
            throw InputError(path, "its density has " + std::to_string(session.density.size()) + " values for the mesh's " +
                                       std::to_string(mesh.vertex_count()) + " vertices");
        mesh.density = session.density;
    }
    request.initial_points = session.points;
    request.initial_weights = session.weights;
    request.pinned = session.pinned;
    request.resume = session.progress;
}

}  // namespace

SampleProgress cli_progress(bool quiet) {
    return [quiet](const SampleStep& step) -> std::optional<std::string> {
        if (!quiet) std::cerr << progress_line(step) << '\n';
        if (stop_requested()) return std::string("interrupted by ") + stop_signal_name();
        return std::nullopt;
    };
}

void add_sample_options(CLI::App* cmd, SampleOptions& o) {
    cmd->add_option("-n", o.n, "Number of points")->check(point_count_check());
    cmd->add_option("--seed", o.seed, "Random seed (same seed, same points)");
    cmd->add_option("--method", o.method, "ccbn (the paper's), cvt, capcvt, poisson or random");
    cmd->add_option(
        "--features", o.features,
        "Sharp features: auto[:ANGLE] (dihedral angle, default 60 degrees), a file of vertex index pairs, or none");
    cmd->add_option("--density", o.density, kDensityHelp);
    cmd->add_option("--classes", o.classes, "Multi-capacity: capacity ratios of the classes, e.g. 1:2");
    cmd->add_option("--class-shares", o.class_shares, "Share of the points per class, e.g. 3:1 (default equal)");
    cmd->add_flag("--ascii", o.ascii, "ASCII PLY output");
    cmd->add_flag("--quiet", o.quiet, "No progress on stderr");
    add_optimizer_options(cmd, o.optimizer);
}

SampleRequest sample_request(const SampleOptions& o) {
    SampleRequest request;
    request.method = parse_sampling_method(o.method);
    request.params = o.optimizer.resolved();
    request.n = o.n;
    request.seed = o.seed;
    request.classes = classes_from(o);
    return request;
}

void apply_session(const std::string& path, const CLI::App& cmd, SampleJob& job, SampleOptions& options) {
    for (const char* option : {"mesh", "-n", "--seed", "--density", "--features", "--classes", "--class-shares", "--method"})
        if (cmd.count(option) > 0)
            throw InputError("--session", std::string("the session sets ") + (std::string(option) == "mesh" ? "the mesh" : option) +
                                              "; leave it out");
    auto session = std::make_shared<const Session>(read_session(path));
    job.mesh = session_mesh_path(path, *session);
    job.session = session;
    job.session_path = path;
    options.n = session->n;
    options.seed = session->seed;
    options.features = session->features;
    options.classes = session->classes;
    options.class_shares = session->shares;
    options.method = "ccbn";
    // The session's parameters, with the ones given on the command line.
    OptimizerOptions& o = options.optimizer;
    OptimizerParams params = session->params;
    for (const OptimizerParamField& field : optimizer_param_fields()) {
        if (cmd.count(std::string("--") + field.name) == 0) continue;
        if (field.real) params.*field.real = o.params.*field.real;
        else params.*field.count = o.params.*field.count;
    }
    o.params = params;
    if (cmd.count("--vertex-step") == 0) o.vertex_step = to_string(params.vertex_step);
    if (cmd.count("--step-rule") == 0) o.step_rule = to_string(params.step_rule);
    if (cmd.count("--solver") == 0) o.solver = to_string(params.solver);
}

SampleJobOutcome run_sample_job(const SampleJob& job, const SampleOptions& options) {
    SampleRequest request = sample_request(options);
    const PointFileFormat format = point_format_for(job.output, options.ascii);
    OutputFiles outputs;
    add_inputs(outputs, job.mesh, options.density, options.features);
    outputs.add(job.output, "-o");
    if (!job.report.empty()) outputs.add(job.report, "--report");
    LoadedMesh loaded = load_mesh_with_density(job.mesh, options.density);
    if (job.session) start_from_session(*job.session, job.session_path, loaded.mesh, request);
    request.features = std::make_shared<const FeatureCurves>(
        job.session && !job.session->feature_edges.empty()
            ? feature_curves_from_edges(loaded.mesh, job.session->feature_edges, job.session_path,
                                        [](size_t k) { return "feature edge " + std::to_string(k) + ": "; })
            : feature_curves_for(loaded.mesh, options.features));

    SampleJobOutcome outcome;
    {
        std::optional<GracefulStop> graceful;  // a signal after this block ends the process (and removes temporaries)
        if (job.graceful_stop) graceful.emplace();
        outcome.result = sample_surface(loaded.mesh, request, cli_progress(options.quiet));
    }
    const SampleResult& result = outcome.result;
    outputs.write(job.output, [&](std::ostream& out) { write_sample_points(out, format, sample_table(result)); });
    outcome.analysis = analyze_point_set(loaded.mesh, result.points, result.diagram, result.targets);
    if (!job.report.empty()) {
        const nlohmann::json report = sample_report(request, result, loaded.mesh, outcome.analysis, job.mesh, options.density);
        outputs.write(job.report, [&](std::ostream& out) { out << std::setprecision(17) << report.dump(1) << '\n'; });
    }
    outputs.commit();
    return outcome;
}

}  // namespace ccbn::cli
