#include "io/sample_output.h"

#include <algorithm>

#include "analysis/spacing_statistics.h"
#include "features/feature_snapping.h"
#include "io/analysis_report.h"
#include "io/optimizer_report.h"

namespace ccbn {

SampleTable sample_table(const SampleResult& r) {
    return {r.points, r.weights, r.diagram.capacity, r.targets, r.face, r.barycentric, r.point_class};
}

void write_sample_points(std::ostream& out, PointFileFormat format, const SampleTable& t) {
    std::vector<double> u, v;
    PointColumns columns;
    columns.doubles.push_back({"capacity", &t.capacity});
    columns.doubles.push_back({"target", &t.targets});
    if (!t.face.empty()) {
        for (const Vec3& l : t.barycentric) u.push_back(l[1]), v.push_back(l[2]);
        columns.doubles.push_back({"u", &u});
        columns.doubles.push_back({"v", &v});
        columns.ints.push_back({"face", &t.face});
    }
    if (!t.point_class.empty()) columns.ints.push_back({"class", &t.point_class});
    write_point_set(out, format, t.points, t.weights, columns);
}

nlohmann::json sample_report(const SampleRequest& request, const SampleResult& result, const SurfaceMesh& mesh,
                             const PointSetAnalysis& analysis, const std::string& mesh_name,
                             const std::string& density_name) {
    nlohmann::json report =
        result.state ? optimizer_report(*result.state, request.params, request.n, mesh_name, request.seed, result.seconds)
                     : nlohmann::json{{"mesh", mesh_name},
                                      {"n", request.n},
                                      {"seed", request.seed},
                                      {"converged", result.converged},
                                      {"message", result.message},
                                      {"timings", {{"total", result.seconds}}}};
    report["method"] = to_string(result.method);
    const auto [lo, hi] = std::minmax_element(mesh.density.begin(), mesh.density.end());
    report["density"] = {{"mode", density_name.empty() ? "as loaded" : density_name}, {"min", *lo}, {"max", *hi}};
    if (result.state && result.state->feature_points > 0 && request.features) {
        const FeatureCurves& features = *request.features;
        const double spacing = hexagonal_spacing(surface_area(mesh), static_cast<int>(result.points.size()));
        report["features"] = {{"curves", features.curves.size()},
                              {"corners", features.corners.size()},
                              {"feature_points", result.state->feature_points},
                              {"corner_points", result.state->corner_points},
                              {"largest_gap_over_spacing", largest_feature_gap(mesh, features, result.points, spacing)}};
    }
    if (!request.classes.ratios.empty())
        report["classes"] = {{"ratios", request.classes.ratios}, {"shares", request.classes.shares}};
    report["analysis"] = analysis_json(analysis);
    return report;
}

}  // namespace ccbn
