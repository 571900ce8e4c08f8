#include "features/feature_curves.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "mesh/mesh_edges.h"
#include "io/input_file.h"
#include "io/text_lines.h"
#include "util/errors.h"
#include "util/parse_number.h"

namespace ccbn {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The angle between the directions of two edges meeting at v, 0 for straight on.
double turning_angle(const SurfaceMesh& mesh, int before, int v, int after) {
    const Vec3 in = (mesh.positions[v] - mesh.positions[before]).normalized();
    const Vec3 out = (mesh.positions[after] - mesh.positions[v]).normalized();
    return std::acos(std::clamp(in.dot(out), -1.0, 1.0));
}

/// Chains feature edges into curves between corners, then closed loops.
FeatureCurves chain(const SurfaceMesh& mesh, const std::vector<MeshEdge>& feature_edges,
                    const std::map<MeshEdge, std::vector<int>>& triangles_of, double corner_angle) {
    std::map<int, std::vector<int>> next;  // feature neighbours of each vertex
    for (const MeshEdge& e : feature_edges) next[e.first].push_back(e.second), next[e.second].push_back(e.first);
    FeatureCurves out;
    for (auto& [v, around] : next) {
        std::sort(around.begin(), around.end());
        const bool corner = around.size() != 2 ||
                            turning_angle(mesh, around[0], v, around[1]) > corner_angle * kPi / 180;
        if (corner) out.corners.push_back(v);
    }
    std::map<MeshEdge, bool> used;
    auto is_corner = [&](int v) { return std::binary_search(out.corners.begin(), out.corners.end(), v); };
    auto walk = [&](int from, int to) {
        FeatureCurve curve;
        curve.vertices = {from};
        int previous = from, current = to;
        used[mesh_edge(from, to)] = true;
        while (true) {
            curve.vertices.push_back(current);
            if (current == from) {
                curve.closed = true;
                break;
            }
            if (is_corner(current)) break;
            const auto& around = next[current];
            int following = around[0] == previous ? around[1] : around[0];
            if (used[mesh_edge(current, following)]) break;
            used[mesh_edge(current, following)] = true;
            previous = current;
            current = following;
        }
        out.curves.push_back(curve);
    };
    for (int c : out.corners)
        for (int to : next[c])
            if (!used[mesh_edge(c, to)]) walk(c, to);
    for (const MeshEdge& e : feature_edges)
        if (!used[e]) walk(e.first, e.second);  // loops without corners
    for (size_t c = 0; c < out.curves.size(); ++c) {
        const auto& v = out.curves[c].vertices;
        for (size_t k = 0; k + 1 < v.size(); ++k) {
            out.edges.push_back({v[k], v[k + 1]});
            out.edge_curve.push_back(static_cast<int>(c));
            out.edge_triangle.push_back(triangles_of.at(mesh_edge(v[k], v[k + 1])).front());
        }
    }
    return out;
}

}  // namespace

FeatureCurves detect_feature_curves(const SurfaceMesh& mesh, double angle_degrees) {
    const auto triangles_of = edge_triangles(mesh);
    const double limit = std::cos(angle_degrees * kPi / 180);
    std::vector<MeshEdge> feature;
    for (const auto& [edge, tris] : triangles_of) {
        if (tris.size() != 2) continue;  // boundaries and non-manifold edges are not sharp features
        const Vec3 n0 = triangle_normal(mesh, tris[0]), n1 = triangle_normal(mesh, tris[1]);
        if (n0.norm() > 0 && n1.norm() > 0 && n0.dot(n1) < limit) feature.push_back(edge);
    }
    return chain(mesh, feature, triangles_of, angle_degrees);
}

FeatureCurves feature_curves_from_edges(const SurfaceMesh& mesh, const std::vector<std::pair<int, int>>& pairs,
                                       const std::string& source, const std::function<std::string(size_t)>& where,
                                       double corner_angle) {
    const auto triangles_of = edge_triangles(mesh);
    std::vector<MeshEdge> feature;
    for (size_t k = 0; k < pairs.size(); ++k) {
        const auto [a, b] = pairs[k];
        if (a < 0 || b < 0 || a >= mesh.vertex_count() || b >= mesh.vertex_count())
            throw InputError(source, where(k) + "vertex index out of range (the mesh has " +
                                         std::to_string(mesh.vertex_count()) + " vertices)");
        if (!triangles_of.count(mesh_edge(a, b)))
            throw InputError(source, where(k) + std::to_string(a) + " " + std::to_string(b) + " is not an edge of the mesh");
        feature.push_back(mesh_edge(a, b));
    }
    std::sort(feature.begin(), feature.end());
    feature.erase(std::unique(feature.begin(), feature.end()), feature.end());
    return chain(mesh, feature, triangles_of, corner_angle);
}

FeatureCurves read_feature_curves(const SurfaceMesh& mesh, const std::string& path, double corner_angle) {
    const std::string text = read_input_file(path);
    std::vector<std::pair<int, int>> pairs;
    std::vector<int> line_of;
    TextLines lines(without_byte_order_mark(text), '#');
    std::string_view line;
    while (lines.next(line)) {
        LineTokens words(line);
        const std::optional<int> a = parse_int(words.next()), b = parse_int(words.next());
        if (!a || !b || !words.at_end())
            throw InputError(path, line_prefix(lines.line_number()) + "expected two vertex indices");
        pairs.emplace_back(*a, *b);
        line_of.push_back(lines.line_number());
    }
    return feature_curves_from_edges(
        mesh, pairs, path, [&](size_t k) { return line_prefix(line_of[k]); }, corner_angle);
}

FeatureCurves feature_curves_for(const SurfaceMesh& mesh, const std::string& spec) {
    if (spec.empty() || spec == "none") return {};
    if (spec == "auto") return detect_feature_curves(mesh);
    if (spec.rfind("auto:", 0) == 0) {
        const std::optional<double> angle = parse_double(spec.substr(5));
        if (!angle || !(*angle > 0 && *angle < 180))
            throw InputError("--features", "'" + spec + "': the angle must be in degrees, between 0 and 180");
        return detect_feature_curves(mesh, *angle);
    }
    return read_feature_curves(mesh, spec);
}

}  // namespace ccbn
