#include "compare_section.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <tbb/global_control.h>

#include "analysis/point_set_analysis.h"
#include "cli_common.h"
#include "headless/headless_snapshot.h"
#include "report/color_bar_labels.h"
#include "report/line_plot.h"
#include "report/spectrum_picture.h"
#include "sampling/surface_sampling.h"
#include "scene/scene_builder.h"

namespace ccbn::cli {
namespace {

/// A column of the comparison: a method run here or a point set from a file.
struct Entry {
    std::string name;
    bool external = false;
    std::vector<Vec3> points;
    std::vector<double> weights, targets;
    double seconds = NAN;
    PointSetAnalysis analysis;
};

Entry run_method_entry(const SurfaceMesh& mesh, SamplingMethod method, int n, std::uint64_t seed) {
    SampleRequest request;
    request.n = n;
    request.seed = seed;
    request.method = method;
    SampleResult result = sample_surface(mesh, request);
    Entry e{to_string(method), false, std::move(result.points), std::move(result.weights), std::move(result.targets),
            result.seconds, {}};
    e.analysis = analyze_point_set(mesh, e.points, result.diagram, e.targets);
    return e;
}

Entry external_entry(const SurfaceMesh& mesh, const ExternalPoints& source) {
    Entry e{source.name, true, source.set.points, source.set.weights, source.set.targets, NAN, {}};
    if (e.targets.size() != e.points.size())
        e.targets.assign(e.points.size(), density_integral(mesh) / e.points.size());
    e.analysis = analyze_point_set(mesh, e.points, e.weights, e.targets);
    return e;
}

report::MethodSummary summarize(const Entry& e) {
    const PointSetAnalysis& a = e.analysis;
    report::MethodSummary m;
    m.name = e.name;
    m.external = e.external;
    m.seconds = e.seconds;
    m.points = a.points;
    m.capacity_rel_std = a.capacity.relative_std;
    m.capacity_max_rel_err = a.capacity.max_relative_error;
    m.valence6_share = a.valence.share(6);
    m.min_spacing = a.spacing.min_relative;
    m.mean_spacing = a.spacing.mean_relative;
    m.peak_frequency = a.radial.peak_frequency;
    m.peak_power = a.radial.peak_power;
    m.low_frequency_power = a.radial.low_frequency_power;
    m.effective_nyquist = a.radial.effective_nyquist;
    m.oscillation = a.radial.oscillation;
    return m;
}

headless::SnapshotRequest picture_request(const std::string& size) {
    headless::SnapshotRequest request;
    std::tie(request.width, request.height) = render::parse_image_size(size);
    return request;
}

/// The cells coloured by capacity error (one colour range for all), and the points alone.
std::pair<render::Image, render::Image> entry_pictures(const SurfaceMesh& mesh, const Entry& e, double error_range,
                                                       const std::string& size) {
    RpdOptions options;
    options.keep_geometry = true;
    const RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, e.points, e.weights, options);
    scene::SceneData data;
    data.mesh = &mesh;
    data.sites = &e.points;
    data.rpd = &rpd;
    data.target_capacity = &e.targets;
    scene::SceneStyle style;
    style.coloring = scene::CellColoring::CapacityError;
    style.error_range = error_range;
    headless::SnapshotRequest request = picture_request(size);
    request.draw.show_points = false;
    const render::Scene cells_scene = scene::build_scene(data, style);
    render::Image cells = headless::render_snapshot(cells_scene, request);
    report::label_color_bar(cells, cells_scene.color_bar);

    style.coloring = scene::CellColoring::Plain;
    request = picture_request(size);
    request.draw.show_cell_boundaries = false;
    request.draw.show_color_bar = false;
    request.draw.point_size = 2;
    render::Image points = headless::render_snapshot(scene::build_scene(data, style), request);
    return {std::move(cells), std::move(points)};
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
    out << "method,points,seconds,capacity_rel_std,capacity_max_rel_err,valence6_share,min_spacing_rel,"
           "mean_spacing_rel,peak_frequency,peak_power,low_frequency_power,effective_nyquist,oscillation\n"
        << std::setprecision(10);
    for (const auto& m : summary.methods)
        out << m.name << ',' << m.points << ',' << m.seconds << ',' << m.capacity_rel_std << ',' << m.capacity_max_rel_err
            << ',' << m.valence6_share << ',' << m.min_spacing << ',' << m.mean_spacing << ',' << m.peak_frequency << ','
            << m.peak_power << ',' << m.low_frequency_power << ',' << m.effective_nyquist << ',' << m.oscillation << '\n';
}

void write_plot(CompareFiles& files, const std::string& prefix, const std::string& name, const std::string& x_name,
                const report::LinePlot& plot) {
    files.write_png(prefix + name + ".png", report::draw_line_plot(plot));
    files.write(prefix + name + ".csv", [&](std::ostream& out) { write_curves_csv(out, x_name, plot.series); });
}

void write_curves(const std::vector<Entry>& entries, const std::string& prefix, CompareFiles& files) {
    report::LinePlot radial{"Radial power (DDA)", "frequency (1 / d_hex)", "power", false, false, {}, 1.0};
    report::LinePlot anisotropy{"Anisotropy", "frequency (1 / d_hex)", "anisotropy (dB)", false, false, {}, NAN};
    report::LinePlot pcf{"Pair correlation", "distance (local spacings)", "g", false, false, {}, 1.0};
    for (size_t m = 0; m < entries.size(); ++m) {
        const PointSetAnalysis& a = entries[m].analysis;
        const report::Rgb color = report::series_color(int(m));
        radial.series.push_back({entries[m].name, a.spectrum.radial_frequency, a.spectrum.radial_power, color});
        anisotropy.series.push_back({entries[m].name, a.spectrum.anisotropy_frequency, a.spectrum.anisotropy_db, color});
        pcf.series.push_back({entries[m].name, a.pair_correlation.radius, a.pair_correlation.value, color});
    }
    write_plot(files, prefix, "radial_power", "frequency", radial);
    write_plot(files, prefix, "anisotropy", "frequency", anisotropy);
    write_plot(files, prefix, "pair_correlation", "distance", pcf);
}

/// The capacity std and the time of every method at every n of the sweep.
void run_sweep(const SurfaceMesh& mesh, const CompareSettings& settings, const std::vector<Entry>& at_n,
               report::CompareSummary& summary, const std::function<void(const std::string&)>& stage) {
    summary.sweep_n = settings.sweep;
    for (size_t m = 0; m < settings.methods.size(); ++m) {
        std::vector<double> stds, seconds;
        for (int n : settings.sweep) {
            const std::string name = to_string(settings.methods[m]);
            if (n == settings.n) {  // measured already
                stage(name + ", n = " + std::to_string(n) + " (done above)");
                stds.push_back(at_n[m].analysis.capacity.relative_std);
                seconds.push_back(at_n[m].seconds);
                continue;
            }
            stage(name + ", n = " + std::to_string(n));
            SampleRequest request;
            request.n = n;
            request.seed = settings.seed;
            request.method = settings.methods[m];
            const SampleResult run = sample_surface(mesh, request);
            stds.push_back(capacity_statistics(run.diagram.capacity, run.targets).relative_std);
            seconds.push_back(run.seconds);
        }
        summary.sweep_std.push_back(stds);
        summary.sweep_seconds.push_back(seconds);
    }
}

void write_sweep(const CompareSettings& settings, const report::CompareSummary& summary, const std::string& prefix,
                 CompareFiles& files) {
    report::LinePlot capacity{"Capacity std against n", "n", "relative capacity std", true, true, {}, NAN};
    report::LinePlot time{"Time against n", "n", "seconds", true, true, {}, NAN};
    const std::vector<double> x(settings.sweep.begin(), settings.sweep.end());
    for (size_t m = 0; m < settings.methods.size(); ++m) {
        const std::string name = to_string(settings.methods[m]);
        capacity.series.push_back({name, x, summary.sweep_std[m], report::series_color(int(m)), true});
        time.series.push_back({name, x, summary.sweep_seconds[m], report::series_color(int(m)), true});
    }
    write_plot(files, prefix, "capacity_vs_n", "n", capacity);
    write_plot(files, prefix, "time_vs_n", "n", time);
}

std::vector<std::string> entry_names(const CompareSettings& settings) {
    std::vector<std::string> names;
    for (SamplingMethod m : settings.methods) names.push_back(to_string(m));
    for (const ExternalPoints& e : settings.external) names.push_back(e.name);
    return names;
}

}  // namespace

std::vector<std::string> section_files(const CompareSettings& settings, const std::string& prefix) {
    std::vector<std::string> names;
    for (const char* curve : {"radial_power", "anisotropy", "pair_correlation"})
        for (const char* ext : {".png", ".csv"}) names.push_back(prefix + curve + ext);
    names.push_back(prefix + "summary.csv");
    if (!settings.sweep.empty())
        for (const char* curve : {"capacity_vs_n", "time_vs_n"})
            for (const char* ext : {".png", ".csv"}) names.push_back(prefix + curve + ext);
    for (SamplingMethod m : settings.methods) names.push_back(prefix + to_string(m) + ".ply");
    for (const std::string& name : entry_names(settings))
        for (const char* suffix : {"_cells.png", "_points.png", "_spectrum.png"}) names.push_back(prefix + name + suffix);
    return names;
}

int section_stages(const CompareSettings& settings) {
    return static_cast<int>(settings.methods.size() * (1 + settings.sweep.size()));
}

report::CompareSummary run_compare_section(const SurfaceMesh& mesh, const std::string& density, const std::string& prefix,
                                           const CompareSettings& settings, CompareFiles& files,
                                           const std::function<void(const std::string&)>& stage) {
    std::vector<Entry> entries;
    for (SamplingMethod method : settings.methods) {
        stage(std::string(to_string(method)) + ", n = " + std::to_string(settings.n));
        entries.push_back(run_method_entry(mesh, method, settings.n, settings.seed));
        const Entry& e = entries.back();
        files.write(prefix + e.name + ".ply",
                    [&](std::ostream& out) { write_point_set(out, PointFileFormat::BinaryPly, e.points, e.weights); });
    }
    for (const ExternalPoints& source : settings.external) entries.push_back(external_entry(mesh, source));

    report::CompareSummary summary;
    summary.density = density;
    summary.prefix = prefix;
    summary.n = settings.n;
    summary.seed = settings.seed;
    summary.threads = static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    std::vector<double> stds;
    for (const Entry& e : entries) {
        summary.methods.push_back(summarize(e));
        stds.push_back(e.analysis.capacity.relative_std);
    }
    // One colour range for all pictures, from the middle method: the best
    // looks white, the worst saturates, the others can be told apart.
    const double error_range = std::clamp(3 * median(stds), 1e-6, 1.0);
    for (const Entry& e : entries) {
        auto [cells, points] = entry_pictures(mesh, e, error_range, settings.size);
        files.write_png(prefix + e.name + "_cells.png", cells);
        files.write_png(prefix + e.name + "_points.png", points);
        files.write_png(prefix + e.name + "_spectrum.png", report::spectrum_picture(e.analysis.spectrum));
    }
    write_curves(entries, prefix, files);
    if (!settings.sweep.empty()) {
        run_sweep(mesh, settings, entries, summary, stage);
        write_sweep(settings, summary, prefix, files);
    }
    files.write(prefix + "summary.csv", [&](std::ostream& out) { write_summary_csv(out, summary); });
    return summary;
}

}  // namespace ccbn::cli
