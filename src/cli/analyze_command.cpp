#include "analyze_command.h"

#include <iomanip>
#include <iostream>

#include "analysis/point_set_analysis.h"
#include "cli_common.h"
#include "io/analysis_report.h"
#include "render/image.h"
#include "report/spectrum_picture.h"
#include "util/errors.h"

namespace ccbn::cli {
namespace {

struct AnalyzeArguments {
    std::string mesh, density, points, json, spectrum_png, radial_csv, anisotropy_csv;
    int threads = 0;
    bool no_spectrum = false;
};

void print_summary(const PointSetAnalysis& a) {
    std::cout << std::setprecision(6) << "points              " << a.points << '\n'
              << "capacity rel std    " << a.capacity.relative_std << '\n'
              << "capacity max rel err " << a.capacity.max_relative_error << '\n'
              << "empty cells         " << a.capacity.empty_cells << '\n'
              << "valence <=4 5 6 7 >=8 " << a.valence.share_at_most(4) << ' ' << a.valence.share(5) << ' '
              << a.valence.share(6) << ' ' << a.valence.share(7) << ' ' << a.valence.share_at_least(8) << '\n'
              << "spacing min / mean  " << a.spacing.min_relative << " / " << a.spacing.mean_relative
              << " (of the local spacing; d_hex = " << a.spacing.hexagonal_spacing << ")\n";
    if (a.spectrum.radial_power.empty()) return;
    std::cout << "radial power peak   " << a.radial.peak_power << " at f = " << a.radial.peak_frequency << " / d_hex\n"
              << "effective Nyquist   " << a.radial.effective_nyquist << " / d_hex, oscillation " << a.radial.oscillation
              << '\n';
}

void run_analyze(const AnalyzeArguments& args) {
    auto threads = limit_threads(args.threads);
    if (args.no_spectrum && !(args.spectrum_png.empty() && args.radial_csv.empty() && args.anisotropy_csv.empty()))
        throw InputError("--no-spectrum", "conflicts with the spectrum outputs");
    OutputFiles outputs;
    add_inputs(outputs, args.mesh, args.density);
    outputs.add_input(args.points);
    const std::pair<const std::string*, const char*> files[] = {{&args.json, "--json"},
                                                                {&args.spectrum_png, "--spectrum"},
                                                                {&args.radial_csv, "--radial-csv"},
                                                                {&args.anisotropy_csv, "--anisotropy-csv"}};
    for (const auto& [path, option] : files)
        if (!path->empty()) outputs.add(*path, option);
    if (!args.spectrum_png.empty()) render::image_format_for(args.spectrum_png);
    LoadedMesh loaded = load_mesh_with_density(args.mesh, args.density);
    PointSet set = read_point_set(args.points);
    if (!set.targets.empty() && set.targets.size() != set.points.size())
        throw InputError(args.points, "the target property needs one value per point");
    AnalysisOptions options;
    options.spectrum = !args.no_spectrum;
    PointSetAnalysis a = analyze_point_set(loaded.mesh, set.points, set.weights, set.targets, options);
    print_summary(a);
    if (!args.json.empty()) {
        nlohmann::json j = analysis_json(a);
        j["mesh"] = args.mesh;
        j["points_file"] = args.points;
        outputs.write(args.json, [&](std::ostream& out) { out << std::setprecision(17) << j.dump(1) << '\n'; });
    }
    if (!args.spectrum_png.empty()) {
        const render::Image picture = report::spectrum_picture(a.spectrum);
        outputs.write(args.spectrum_png, [&](std::ostream& out) {
            render::encode_image(picture, render::image_format_for(args.spectrum_png), out);
        });
    }
    if (!args.radial_csv.empty())
        outputs.write(args.radial_csv, [&](std::ostream& out) { write_radial_power_csv(a.spectrum, out); });
    if (!args.anisotropy_csv.empty())
        outputs.write(args.anisotropy_csv, [&](std::ostream& out) { write_anisotropy_csv(a.spectrum, out); });
    outputs.commit();
}

}  // namespace

void add_analyze_command(CLI::App& app) {
    auto args = std::make_shared<AnalyzeArguments>();
    CLI::App* cmd =
        app.add_subcommand("analyze", "Measures of a point set: capacity error, valences, spacing, spectrum");
    cmd->add_option("mesh", args->mesh, "Mesh file")->required();
    cmd->add_option("--points", args->points, "Points (PLY with optional weight/target, or text 'x y z [w]')")
        ->required();
    cmd->add_option("--density", args->density, kDensityHelp);
    cmd->add_option("--json", args->json, "Write the measures as JSON");
    cmd->add_option("--spectrum", args->spectrum_png, "Write the 2D DDA spectrum as PNG");
    cmd->add_option("--radial-csv", args->radial_csv, "Write the radial power curve as CSV");
    cmd->add_option("--anisotropy-csv", args->anisotropy_csv, "Write the anisotropy curve as CSV");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    cmd->add_flag("--no-spectrum", args->no_spectrum, "Skip the spectral analysis");
    cmd->callback([args] { run_analyze(*args); });
}

}  // namespace ccbn::cli
