#include "io/remesh_report.h"

#include <cstdio>
#include <sstream>

namespace ccbn {

nlohmann::json topology_json(const SurfaceTopology& t) {
    return {{"vertices", t.vertices},
            {"isolated_vertices", t.isolated_vertices},
            {"triangles", t.triangles},
            {"edges", t.edges},
            {"components", t.components},
            {"boundary_edges", t.boundary_edges},
            {"boundary_loops", t.boundary_loops},
            {"genus", t.genus},
            {"euler_characteristic", t.euler_characteristic()},
            {"manifold", t.manifold()},
            {"oriented", t.oriented()},
            {"watertight", t.watertight()},
            {"non_manifold_edges", t.non_manifold_edges},
            {"non_manifold_vertices", t.non_manifold_vertices},
            {"misoriented_edges", t.misoriented_edges},
            {"duplicate_triangles", t.duplicate_triangles}};
}

nlohmann::json points_json(const std::vector<Vec3>& points) {
    nlohmann::json list = nlohmann::json::array();
    for (const Vec3& p : points) list.push_back({p.x(), p.y(), p.z()});
    return list;
}

nlohmann::json repairs_json(const RemeshRepairs& r) {
    nlohmann::json log = nlohmann::json::array();
    for (const RemeshRepair& entry : r.log) log.push_back({{"what", entry.what}, {"where", {entry.where.x(), entry.where.y(), entry.where.z()}}, {"serious", entry.serious}});
    return {{"triangles_left_out", r.left_out},
            {"second_fan_triangles", r.fan_triangles},
            {"holes_closed", r.holes_closed},
            {"hole_triangles", r.hole_triangles},
            {"holes_left_open", r.holes_left_open},
            {"large_holes", r.large_holes},
            {"vertices_inserted", r.vertices_inserted},
            {"flips", r.flips},
            {"log", log}};
}

nlohmann::json remesh_json(const Remesh& remesh) {
    const RemeshMeasures& m = remesh.measures;
    const TriangleQuality& q = m.quality;
    nlohmann::json valence = nlohmann::json::object();
    for (const auto& [v, count] : q.valence) valence[std::to_string(v)] = count;
    return {{"input", topology_json(m.input)},
            {"output", topology_json(m.output)},
            {"topology_kept", m.topology_kept()},
            {"angles",
             {{"min_degrees", q.min_angle},
              {"max_degrees", q.max_angle},
              {"mean_min_degrees", q.mean_min_angle},
              {"share_below_30", q.share_below_30},
              {"share_below_10", q.share_below_10}}},
            {"aspect_ratio", {{"max", q.max_aspect_ratio}, {"mean", q.mean_aspect_ratio}}},
            {"degenerate_triangles", q.degenerate_triangles},
            {"valence", valence},
            {"hausdorff",
             {{"input_to_remesh", m.hausdorff.a_to_b},
              {"remesh_to_input", m.hausdorff.b_to_a},
              {"two_sided", m.hausdorff.two_sided()},
              {"over_diagonal", m.hausdorff.two_sided() / m.diagonal}}},
            {"features",
             {{"segments", m.feature_segments},
              {"segments_kept", m.feature_segments_kept},
              {"corners", m.corners},
              {"corners_kept", m.corners_kept},
              {"segments_missing", points_json(m.segments_missing)}}},
            {"cell_share_deviation", {{"max_relative", m.max_cell_deviation}}},
            {"vertex_area_share_deviation", {{"max_relative", m.max_share_deviation}, {"mean_relative", m.mean_share_deviation}}},
            {"dual",
             {{"outvoted", remesh.outvoted},
              {"split_orientation", remesh.split_orientation},
              {"cells_in_pieces", remesh.cells_in_pieces},
              {"off_main_component", remesh.off_main}}},
            {"repairs", repairs_json(remesh.repairs)}};
}

std::string valence_line(const TriangleQuality& q) {
    int total = 0;
    for (const auto& [valence, count] : q.valence) total += count;
    std::string line;
    char part[48];
    for (const auto& [valence, count] : q.valence) {
        std::snprintf(part, sizeof part, "%s%d: %.1f%%", line.empty() ? "" : ", ", valence, 100.0 * count / total);
        line += part;
    }
    return line.empty() ? "none" : line;
}

std::string raised_line(const std::vector<DensityRaise>& raised) {
    if (raised.empty()) return "";
    char text[256];
    std::snprintf(text, sizeof text, "\nresampled: %d time%s, the density raised %gx around %zu repairs (where: --report)",
                  raised.back().round, raised.back().round == 1 ? "" : "s", raised.front().factor, raised.size());
    return text;
}

std::string repairs_line(const RemeshRepairs& r) {
    if (r.total() == 0) return "none (the dual is a manifold as it is)";
    char text[256];
    std::snprintf(text, sizeof text, "%d triangles left out, %d of second fans, %d holes closed with %d triangles, "
                  "%d left open, %d vertices put into triangles, %d edges of those flipped (where: --report)",
                  r.left_out, r.fan_triangles, r.holes_closed, r.hole_triangles, r.holes_left_open, r.vertices_inserted,
                  r.flips);
    return text;
}

nlohmann::json remesh_run_json(const RemeshRun& run) {
    nlohmann::json j = remesh_json(run.remesh);
    nlohmann::json raised = nlohmann::json::array();
    for (const DensityRaise& r : run.raised)
        raised.push_back({{"round", r.round}, {"where", {r.where.x(), r.where.y(), r.where.z()}}, {"radius", r.radius}, {"factor", r.factor}});
    j["density_raised"] = raised;
    return j;
}

std::string remesh_summary(const RemeshRun& run) {
    const Remesh& remesh = run.remesh;
    const RemeshMeasures& m = remesh.measures;
    const SurfaceTopology &in = m.input, &out = m.output;
    char text[1024];
    std::snprintf(text, sizeof text,
                  "remesh:    %d vertices, %d triangles, %s%s, %d component%s, %d boundary loop%s, genus %d\n"
                  "input:     %d component%s, %d boundary loop%s, genus %d: topology %s\n"
                  "angles:    min %.2f, max %.2f degrees; %.3f%% under 30, %.3f%% under 10\n"
                  "aspect:    max %.3g, mean %.4f\n"
                  "valence:   %s\n"
                  "hausdorff: %.4g (%.4f%% of the diagonal)\n"
                  "features:  %d of %d curve segments are edges, %d of %d corners are vertices\n"
                  "shares:    cells within %.2g of their targets; vertex areas within %.1f%% (mean %.1f%%)\n"
                  "repairs:   %s%s",
                  out.vertices, out.triangles, out.manifold() ? "manifold" : "NOT manifold",
                  out.oriented() ? "" : ", NOT oriented", out.components, out.components == 1 ? "" : "s",
                  out.boundary_loops, out.boundary_loops == 1 ? "" : "s", out.genus, in.components,
                  in.components == 1 ? "" : "s", in.boundary_loops, in.boundary_loops == 1 ? "" : "s", in.genus,
                  m.topology_kept() ? "kept" : "NOT kept", m.quality.min_angle, m.quality.max_angle,
                  100 * m.quality.share_below_30, 100 * m.quality.share_below_10, m.quality.max_aspect_ratio,
                  m.quality.mean_aspect_ratio, valence_line(m.quality).c_str(), m.hausdorff.two_sided(), 100 * m.hausdorff.two_sided() / m.diagonal,
                  m.feature_segments_kept, m.feature_segments, m.corners_kept, m.corners,
                  m.max_cell_deviation, 100 * m.max_share_deviation, 100 * m.mean_share_deviation,
                  repairs_line(remesh.repairs).c_str(), raised_line(run.raised).c_str());
    return text;
}

}  // namespace ccbn
