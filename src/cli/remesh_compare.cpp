#include "remesh_compare.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "compare_files.h"
#include "headless/headless_snapshot.h"
#include "io/remesh_report.h"
#include "io/triangle_mesh_writer.h"
#include "remesh/isotropic_remeshing_baseline.h"
#include "scene/scene_builder.h"
#include "util/stopwatch.h"

namespace ccbn::cli {
namespace {

struct Column {
    std::string name, file;  ///< file: without extension
    Remesh remesh;
    double seconds;
};

render::Image picture(const Remesh& remesh) {
    SurfaceMesh mesh;
    mesh.positions = remesh.positions;
    mesh.triangles = remesh.triangles;
    mesh.density.assign(mesh.positions.size(), 1.0);
    scene::SceneData data;
    data.mesh = &mesh;
    scene::SceneStyle style;
    style.coloring = scene::CellColoring::Plain;
    headless::SnapshotRequest request;
    request.width = 900;
    request.height = 700;
    request.draw.show_points = false;
    request.draw.show_cell_boundaries = false;
    request.draw.show_wireframe = true;
    request.draw.show_color_bar = false;
    return headless::render_snapshot(scene::build_scene(data, style), request);
}

std::string number(double value, const char* format) {
    if (!std::isfinite(value)) return "-";
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

double valence_share(const TriangleQuality& q, int valence) {
    int total = 0;
    for (const auto& [v, count] : q.valence) total += count;
    return total == 0 ? 0 : double(q.valence.count(valence) ? q.valence.at(valence) : 0) / total;
}

void write_markdown(const RemeshComparison& c, const std::vector<Column>& columns, std::ostream& out) {
    out << "# Remeshing " << c.mesh_path << " at " << columns.front().remesh.measures.output.vertices << " vertices\n\n"
        << "ccbn: the restricted regular triangulation of a ccbn sample (seed " << c.request.seed << "); cvt: the same dual of "
        << "a CVT sample; cgal isotropic: `CGAL::Polygon_mesh_processing::isotropic_remeshing`, 5 iterations, the edge length "
        << "searched for the vertex count, features and boundary constrained.\n\n|  |";
    for (const Column& col : columns) out << ' ' << col.name << " |";
    out << "\n|---|";
    for (size_t k = 0; k < columns.size(); ++k) out << "---|";
    out << '\n';
    auto row = [&](const char* label, auto value) {
        out << "| " << label << " |";
        for (const Column& col : columns) out << ' ' << value(col) << " |";
        out << '\n';
    };
    row("vertices", [](const Column& k) { return std::to_string(k.remesh.measures.output.vertices); });
    row("triangles", [](const Column& k) { return std::to_string(k.remesh.measures.output.triangles); });
    row("manifold", [](const Column& k) { return std::string(k.remesh.measures.output.manifold() ? "yes" : "NO"); });
    row("topology as the input", [](const Column& k) { return std::string(k.remesh.measures.topology_kept() ? "yes" : "NO"); });
    row("genus / boundary loops", [](const Column& k) {
        return std::to_string(k.remesh.measures.output.genus) + " / " + std::to_string(k.remesh.measures.output.boundary_loops);
    });
    row("min angle (degrees)", [](const Column& k) { return number(k.remesh.measures.quality.min_angle, "%.2f"); });
    row("angles under 30", [](const Column& k) { return number(100 * k.remesh.measures.quality.share_below_30, "%.3f%%"); });
    row("angles under 10", [](const Column& k) { return number(100 * k.remesh.measures.quality.share_below_10, "%.3f%%"); });
    row("max / mean aspect ratio", [](const Column& k) {
        return number(k.remesh.measures.quality.max_aspect_ratio, "%.3g") + " / " +
               number(k.remesh.measures.quality.mean_aspect_ratio, "%.4f");
    });
    row("valence 6", [](const Column& k) { return number(100 * valence_share(k.remesh.measures.quality, 6), "%.1f%%"); });
    row("Hausdorff / diagonal", [](const Column& k) {
        return number(100 * k.remesh.measures.hausdorff.two_sided() / k.remesh.measures.diagonal, "%.3f%%");
    });
    row("feature segments as edges", [](const Column& k) {
        return std::to_string(k.remesh.measures.feature_segments_kept) + " of " + std::to_string(k.remesh.measures.feature_segments);
    });
    row("cell share, max deviation", [](const Column& k) { return number(k.remesh.measures.max_cell_deviation, "%.2g"); });
    row("vertex area share, max deviation", [](const Column& k) { return number(100 * k.remesh.measures.max_share_deviation, "%.1f%%"); });
    row("seconds", [](const Column& k) { return number(k.seconds, "%.2f"); });
    out << "\nThe cell share is the vertex's restricted power cell (its point's share of the surface) against its target; "
           "CGAL's vertices have no cells. The vertex area share is a third of the area of the triangles at the vertex.\n\n";
    for (const Column& col : columns) out << "## " << col.name << "\n\n![" << col.name << "](" << col.file << ".png)\n\n";
}

}  // namespace

void write_remesh_comparison(const std::string& folder, const std::vector<std::string>& inputs,
                             const RemeshComparison& c, bool quiet) {
    std::vector<std::string> names = {"report.md", "report.json"};
    for (const char* file : {"ccbn", "cvt", "cgal_isotropic"}) names.push_back(std::string(file) + ".ply"), names.push_back(std::string(file) + ".png");
    CompareFiles files(folder, inputs, names);
    std::vector<Column> columns;
    columns.push_back({"ccbn", "ccbn", c.ccbn.remesh, c.ccbn_seconds});

    if (!quiet) std::cerr << "ccbn remesh: the CVT sample's dual\n";
    Clock::time_point start = Clock::now();
    SampleRequest cvt = c.request;
    cvt.method = SamplingMethod::Cvt;
    cvt.features = nullptr;
    const SampleResult sample = sample_surface(c.mesh, cvt);
    columns.push_back({"cvt", "cvt",
                       remesh_from_points(c.mesh, sample.points, std::vector<double>(sample.points.size(), 0.0), {}, c.features),
                       seconds_since(start)});

    if (!quiet) std::cerr << "ccbn remesh: CGAL's isotropic remeshing\n";
    start = Clock::now();
    const IsotropicRemesh cgal = cgal_isotropic_remeshing(c.mesh, c.ccbn.remesh.measures.output.vertices, c.features);
    Remesh baseline;
    baseline.positions = cgal.positions;
    baseline.triangles = cgal.triangles;
    const double cgal_seconds = seconds_since(start);
    baseline.measures = measure_remesh(c.mesh, baseline.positions, baseline.triangles, {}, {}, c.features);
    columns.push_back({"cgal isotropic", "cgal_isotropic", std::move(baseline), cgal_seconds});

    nlohmann::json report = nlohmann::json::object();
    for (const Column& col : columns) {
        files.write(col.file + ".ply", [&](std::ostream& out) {
            write_triangle_mesh(out, MeshFileFormat::Ply, col.remesh.positions, col.remesh.triangles);
        });
        files.write_png(col.file + ".png", picture(col.remesh));
        report[col.file] = remesh_json(col.remesh);
        report[col.file]["seconds"] = col.seconds;
    }
    report["cgal_isotropic"]["edge_length"] = cgal.edge_length;
    report["cgal_isotropic"]["runs"] = cgal.runs;
    files.write("report.json", [&](std::ostream& out) { out << std::setprecision(17) << report.dump(1) << '\n'; });
    files.write("report.md", [&](std::ostream& out) { write_markdown(c, columns, out); });
    files.commit();
    if (!quiet) std::cerr << "ccbn remesh: wrote " << files.path("report.md") << '\n';
}

}  // namespace ccbn::cli
