#include "compare_command.h"

#include <tbb/global_control.h>

#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "analysis/point_set_analysis.h"
#include "cli_common.h"
#include "headless/headless_snapshot.h"
#include "io/analysis_report.h"
#include "sampling/surface_sampling.h"
#include "render/image.h"
#include "report/color_bar_labels.h"
#include "report/compare_report.h"
#include "report/line_plot.h"
#include "report/spectrum_picture.h"
#include "scene/scene_builder.h"
#include "util/errors.h"
#include "util/output_files.h"
#include "util/parse_number.h"

namespace ccbn::cli {
namespace {

struct CompareArguments {
    std::string mesh, density, out, methods = "ccbn,cvt,capcvt,poisson,random", sweep = "1000,2000,5000,10000,20000";
    std::string size = "800x600";
    int n = 0, threads = 0;
    unsigned long seed = 1;
    bool quiet = false;
};

struct MethodResult {
    SampleResult run;
    PointSetAnalysis analysis;
};

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, separator);)
        if (!part.empty()) parts.push_back(part);
    return parts;
}

std::vector<int> parse_sweep(const std::string& text) {
    std::vector<int> sizes;
    if (text == "none") return sizes;
    for (const std::string& part : split(text, ',')) {
        const std::optional<int> n = parse_int(part);
        if (!n || *n < 1)
            throw InputError("--sweep", "expected point counts like 1000,2000 (or none), got '" + part + "'");
        sizes.push_back(*n);
    }
    return sizes;
}

/// The files compare writes into its folder, declared before any work.
class CompareFiles {
public:
    CompareFiles(const CompareArguments& args, const std::vector<SamplingMethod>& methods, bool sweep)
        : folder_(args.out) {
        add_inputs(outputs_, args.mesh, args.density);
        outputs_.add_folder(args.out, "--out");
        std::vector<std::string> names = {"radial_power.png", "anisotropy.png", "radial_power.csv",
                                          "anisotropy.csv",   "summary.csv",    "report.md"};
        if (sweep) names.insert(names.end(), {"capacity_vs_n.png", "capacity_vs_n.csv"});
        for (SamplingMethod m : methods)
            for (const char* suffix : {".ply", "_cells.png", "_spectrum.png"})
                names.push_back(to_string(m) + std::string(suffix));
        for (const std::string& name : names) outputs_.add(path(name), "--out");
    }
    std::string path(const std::string& name) const { return (folder_ / name).string(); }
    void write(const std::string& name, const std::function<void(std::ostream&)>& fill) {
        outputs_.write(path(name), fill);
    }
    void write_png(const std::string& name, const render::Image& image) {
        write(name, [&](std::ostream& out) { render::encode_image(image, render::ImageFormat::Png, out); });
    }
    void commit() { outputs_.commit(); }

private:
    std::filesystem::path folder_;
    OutputFiles outputs_;
};

report::MethodSummary summarize(const MethodResult& r) {
    const PointSetAnalysis& a = r.analysis;
    report::MethodSummary m;
    m.name = to_string(r.run.method);
    m.seconds = r.run.seconds;
    m.capacity_rel_std = a.capacity.relative_std;
    m.capacity_max_rel_err = a.capacity.max_relative_error;
    m.valence6_share = a.valence.share(6);
    m.min_spacing = a.spacing.min_relative;
    m.mean_spacing = a.spacing.mean_relative;
    const Spectrum& s = a.spectrum;
    int low = 0;
    for (size_t k = 0; k < s.radial_power.size(); ++k) {
        if (s.radial_power[k] > m.peak_power)
            m.peak_power = s.radial_power[k], m.peak_frequency = s.radial_frequency[k];
        if (s.radial_frequency[k] < 0.5) m.low_frequency_power += s.radial_power[k], ++low;
    }
    if (low > 0) m.low_frequency_power /= low;
    return m;
}

/// The cells coloured by capacity error, one colour range for all methods.
render::Image cells_picture(const SurfaceMesh& mesh, const SampleResult& run, double error_range,
                            const std::string& size) {
    RpdOptions options;
    options.keep_geometry = true;
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, run.points, run.weights, options);
    scene::SceneData data;
    data.mesh = &mesh;
    data.sites = &run.points;
    data.rpd = &rpd;
    data.target_capacity = &run.targets;
    scene::SceneStyle style;
    style.coloring = scene::CellColoring::CapacityError;
    style.error_range = error_range;
    headless::SnapshotRequest request;
    std::tie(request.width, request.height) = render::parse_image_size(size);
    request.draw.show_points = false;
    const render::Scene scene = scene::build_scene(data, style);
    render::Image image = headless::render_snapshot(scene, request);
    report::label_color_bar(image, scene.color_bar);
    return image;
}

/// One CSV of curves sharing an x column: x, then one column per series.
void write_curves_csv(std::ostream& out, const std::string& x_name, const std::vector<report::PlotSeries>& series) {
    out << x_name;
    for (const auto& s : series) out << ',' << s.name;
    out << '\n' << std::setprecision(10);
    const size_t rows = series.empty() ? 0 : series.front().x.size();
    for (size_t k = 0; k < rows; ++k) {
        out << series.front().x[k];
        for (const auto& s : series) out << ',' << (k < s.y.size() ? s.y[k] : NAN);
        out << '\n';
    }
}

void write_summary_csv(std::ostream& out, const report::CompareSummary& summary) {
    out << "method,seconds,capacity_rel_std,capacity_max_rel_err,valence6_share,min_spacing_rel,mean_spacing_rel,"
           "peak_frequency,peak_power,low_frequency_power\n"
        << std::setprecision(10);
    for (const auto& m : summary.methods)
        out << m.name << ',' << m.seconds << ',' << m.capacity_rel_std << ',' << m.capacity_max_rel_err << ','
            << m.valence6_share << ',' << m.min_spacing << ',' << m.mean_spacing << ',' << m.peak_frequency << ','
            << m.peak_power << ',' << m.low_frequency_power << '\n';
}

void write_spectrum_figures(const std::vector<MethodResult>& results, CompareFiles& files) {
    report::LinePlot radial{"Radial power (DDA)", "frequency (1 / d_hex)", "power", false, false, {}, 1.0};
    report::LinePlot anisotropy{"Anisotropy", "frequency (1 / d_hex)", "anisotropy (dB)", false, false, {}, NAN};
    for (size_t m = 0; m < results.size(); ++m) {
        const Spectrum& s = results[m].analysis.spectrum;
        const std::string name = to_string(results[m].run.method);
        radial.series.push_back({name, s.radial_frequency, s.radial_power, report::series_color(int(m))});
        anisotropy.series.push_back({name, s.anisotropy_frequency, s.anisotropy_db, report::series_color(int(m))});
        files.write_png(name + "_spectrum.png", report::spectrum_picture(s));
    }
    files.write_png("radial_power.png", report::draw_line_plot(radial));
    files.write_png("anisotropy.png", report::draw_line_plot(anisotropy));
    files.write("radial_power.csv", [&](std::ostream& out) { write_curves_csv(out, "frequency", radial.series); });
    files.write("anisotropy.csv", [&](std::ostream& out) { write_curves_csv(out, "frequency", anisotropy.series); });
}

void run_compare(const CompareArguments& args) {
    auto threads = limit_threads(args.threads);
    std::vector<SamplingMethod> methods;
    for (const std::string& name : split(args.methods, ',')) methods.push_back(parse_sampling_method(name));
    if (methods.empty()) throw InputError("--methods", "name at least one method");
    const std::vector<int> sweep = parse_sweep(args.sweep);
    render::parse_image_size(args.size);  // fail early on a bad size
    CompareFiles files(args, methods, !sweep.empty());
    LoadedMesh loaded = load_mesh_with_density(args.mesh, args.density);
    const SurfaceMesh& mesh = loaded.mesh;
    validate_point_count(mesh, args.n);
    for (int n : sweep) validate_point_count(mesh, n);

    const int stages = static_cast<int>(methods.size() * (1 + sweep.size()));
    int stage = 0;
    auto progress = [&](const std::string& what) {
        ++stage;
        if (!args.quiet) std::cerr << "ccbn compare: [" << stage << "/" << stages << "] " << what << std::endl;
    };
    auto run_at = [&](SamplingMethod method, int n) {
        SampleRequest request;
        request.n = n;
        request.seed = args.seed;
        request.method = method;
        progress(std::string(to_string(method)) + ", n = " + std::to_string(n));
        return sample_surface(mesh, request);
    };

    std::vector<MethodResult> results;
    for (SamplingMethod method : methods) {
        MethodResult r{run_at(method, args.n), {}};
        r.analysis = analyze_point_set(mesh, r.run.points, r.run.diagram, r.run.targets);
        files.write(std::string(to_string(method)) + ".ply", [&](std::ostream& out) {
            write_point_set(out, PointFileFormat::BinaryPly, r.run.points, r.run.weights);
        });
        results.push_back(std::move(r));
    }
    report::CompareSummary summary;
    summary.mesh = args.mesh;
    summary.n = args.n;
    summary.seed = args.seed;
    summary.threads = static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    std::vector<double> stds;
    for (const MethodResult& r : results) {
        summary.methods.push_back(summarize(r));
        stds.push_back(r.analysis.capacity.relative_std);
    }
    // One colour range for all pictures, from the middle method: the best
    // looks white, the worst saturates, the others can be told apart.
    const double error_range = std::clamp(3 * median(stds), 1e-6, 1.0);
    for (const MethodResult& r : results)
        files.write_png(std::string(to_string(r.run.method)) + "_cells.png",
                        cells_picture(mesh, r.run, error_range, args.size));
    write_spectrum_figures(results, files);

    summary.sweep_n = sweep;
    report::LinePlot sweep_plot{"Capacity std against n", "n", "relative capacity std", true, true, {}, NAN};
    for (size_t m = 0; m < methods.size(); ++m) {
        std::vector<double> x, y;
        for (int n : sweep) {
            x.push_back(n);
            if (n == args.n) {  // measured above
                progress(std::string(to_string(methods[m])) + ", n = " + std::to_string(n) + " (done above)");
                y.push_back(results[m].analysis.capacity.relative_std);
                continue;
            }
            const SampleResult run = run_at(methods[m], n);
            y.push_back(capacity_statistics(run.diagram.capacity, run.targets).relative_std);
        }
        summary.sweep_std.push_back(y);
        sweep_plot.series.push_back({to_string(methods[m]), x, y, report::series_color(int(m)), true});
    }
    if (!sweep.empty()) {
        files.write_png("capacity_vs_n.png", report::draw_line_plot(sweep_plot));
        files.write("capacity_vs_n.csv", [&](std::ostream& out) { write_curves_csv(out, "n", sweep_plot.series); });
    }
    files.write("summary.csv", [&](std::ostream& out) { write_summary_csv(out, summary); });
    files.write("report.md", [&](std::ostream& out) { report::write_compare_markdown(summary, out); });
    files.commit();
    if (!args.quiet) std::cerr << "ccbn compare: wrote " << files.path("report.md") << '\n';
}

}  // namespace

void add_compare_command(CLI::App& app) {
    auto args = std::make_shared<CompareArguments>();
    CLI::App* cmd =
        app.add_subcommand("compare", "Compare ccbn with the baselines: table, spectra, figures (report.md)");
    cmd->add_option("mesh", args->mesh, "Mesh file")->required();
    cmd->add_option("-n", args->n, "Number of points")->required();
    cmd->add_option("--methods", args->methods, "Comma-separated: ccbn, cvt, capcvt, poisson, random");
    cmd->add_option("--out", args->out, "Output folder (created if missing)")->required();
    cmd->add_option("--sweep", args->sweep, "Point counts of the capacity-std sweep, or none");
    cmd->add_option("--seed", args->seed, "Random seed");
    cmd->add_option("--density", args->density, kDensityHelp);
    cmd->add_option("--size", args->size, "Size of the cell pictures, WIDTHxHEIGHT");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
    cmd->callback([args] { run_compare(*args); });
}

}  // namespace ccbn::cli
