// ccbn remesh: the restricted regular triangulation of a sample as a mesh.
#include "remesh_command.h"

#include <iomanip>
#include <iostream>
#include <optional>

#include "cli_common.h"
#include "io/remesh_report.h"
#include "io/sample_output.h"
#include "io/triangle_mesh_writer.h"
#include "remesh_compare.h"
#include "sample_job.h"
#include "util/errors.h"
#include "util/interruption.h"
#include "util/stopwatch.h"

namespace ccbn::cli {
namespace {

struct RemeshArguments {
    std::string mesh, output, points, report, points_out, compare;
    SampleOptions options;
    int threads = 0;
};

/// The remesh of a sample taken here (resampled where too thin, see
/// remesh_surface), its points written to --points-out if asked.
RemeshRun sample_and_remesh(const LoadedMesh& loaded, const RemeshArguments& args, OutputFiles& outputs) {
    SampleRequest request = sample_request(args.options);
    request.features = std::make_shared<const FeatureCurves>(feature_curves_for(loaded.mesh, args.options.features));
    RemeshRun run;
    {
        GracefulStop graceful;  // the first Ctrl-C ends a sampling with its best state
        run = remesh_surface(loaded.mesh, request, cli_progress(args.options.quiet));
    }
    if (!run.sample.converged) std::cerr << "ccbn: warning: " << run.sample.message << '\n';
    if (!args.points_out.empty()) {
        const PointFileFormat format = point_format_for(args.points_out, args.options.ascii);
        outputs.write(args.points_out, [&](std::ostream& out) { write_sample_points(out, format, sample_table(run.sample)); });
    }
    return run;
}

RemeshRun remesh_given_points(const LoadedMesh& loaded, const RemeshArguments& args) {
    const PointSet set = read_point_set(args.points);
    const FeatureCurves features = remesh_features(loaded.mesh, feature_curves_for(loaded.mesh, args.options.features));
    RemeshRun run;
    run.remesh = remesh_from_points(loaded.mesh, set.points, set.weights, set.targets, features);
    return run;
}

/// False when the sampling stopped short (its best state was remeshed and written).
bool run_remesh(const RemeshArguments& args) {
    auto threads = limit_threads(args.threads);
    const MeshFileFormat format = mesh_format_for(args.output);
    if (args.points.empty() && args.options.n <= 0) throw InputError("-n", "give the number of points (or --points FILE)");
    OutputFiles outputs;
    add_inputs(outputs, args.mesh, args.options.density, args.options.features);
    outputs.add_input(args.points);
    outputs.add(args.output, "-o");
    if (!args.report.empty()) outputs.add(args.report, "--report");
    if (!args.points_out.empty()) outputs.add(args.points_out, "--points-out");
    if (!args.compare.empty() && !args.points.empty()) throw InputError("--compare", "samples here; leave out --points");
    const LoadedMesh loaded = load_mesh_with_density(args.mesh, args.options.density);
    const Clock::time_point start = Clock::now();

    const RemeshRun run = args.points.empty() ? sample_and_remesh(loaded, args, outputs) : remesh_given_points(loaded, args);
    const Remesh& remesh = run.remesh;
    const double seconds = seconds_since(start);
    outputs.write(args.output, [&](std::ostream& out) { write_triangle_mesh(out, format, remesh.positions, remesh.triangles); });
    if (!args.report.empty())
        outputs.write(args.report, [&](std::ostream& out) { out << std::setprecision(17) << remesh_run_json(run).dump(1) << '\n'; });
    outputs.commit();
    if (!args.options.quiet) std::cerr << remesh_summary(run) << '\n';
    if (args.points.empty() && !run.sample.converged) return false;  // no comparison after a stop
    if (!args.compare.empty()) {
        const FeatureCurves features = remesh_features(loaded.mesh, feature_curves_for(loaded.mesh, args.options.features));
        std::vector<std::string> inputs = {args.mesh, args.output, args.report, args.points_out};
        write_remesh_comparison(args.compare, inputs, {run.mesh, features, run, seconds, sample_request(args.options), args.mesh},
                                args.options.quiet);
    }
    return true;
}

}  // namespace

void add_remesh_command(CLI::App& app) {
    auto args = std::make_shared<RemeshArguments>();
    args->options.optimizer.params.noise_sigma = kRemeshNoise;  // shown as --noise's default
    CLI::App* cmd = app.add_subcommand(
        "remesh", "The restricted regular triangulation of a sample, as a mesh (samples with --noise 0.2 unless given)");
    cmd->add_option("mesh", args->mesh, "Mesh file")->required();
    cmd->add_option("-o,--output", args->output, "Remesh: .ply (binary), .off or .obj")->required();
    cmd->add_option("--points", args->points, "Triangulate these points (PLY with weights, from ccbn sample) instead of sampling");
    cmd->add_option("--points-out", args->points_out, "Also write the sample (as ccbn sample -o does)");
    cmd->add_option("--report", args->report, "Write the measures as JSON");
    cmd->add_option("--compare", args->compare,
                    "Also remesh with the CVT dual and CGAL's isotropic remeshing at the same vertex count: meshes, "
                    "pictures and a table in this folder (report.md)");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    add_sample_options(cmd, args->options);
    cmd->callback([args] {
        if (!run_remesh(*args)) throw CLI::RuntimeError(2);  // as ccbn sample: written, but stopped short
    });
}

}  // namespace ccbn::cli
