#include "scene/scene_builder.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "scene/colormaps.h"
#include "util/errors.h"

namespace ccbn::scene {
namespace {

using render::Float3;
using render::Rgb;

Float3 to_float(const Vec3& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

std::vector<Vec3> vertex_normals(const SurfaceMesh& mesh) {
    std::vector<Vec3> normals(mesh.positions.size(), Vec3::Zero());
    for (int t = 0; t < mesh.triangle_count(); ++t) {
        Vec3 n = (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0));
        for (int v : mesh.triangles[t]) normals[v] += n;  // area weighted
    }
    for (Vec3& n : normals) n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 0, 1);
    return normals;
}

}  // namespace

render::TriangleMesh bare_mesh(const SurfaceMesh& mesh, const Rgb& color) {
    render::TriangleMesh bare;
    std::vector<Vec3> normals = vertex_normals(mesh);
    for (int v = 0; v < mesh.vertex_count(); ++v) {
        bare.positions.push_back(to_float(mesh.positions[v]));
        bare.normals.push_back(to_float(normals[v]));
    }
    bare.colors.assign(mesh.positions.size(), color);
    for (const Triangle& t : mesh.triangles)
        for (int v : t) bare.indices.push_back(static_cast<std::uint32_t>(v));
    return bare;
}

namespace {

void add_mesh_surface(const SurfaceMesh& mesh, render::TriangleMesh bare, bool by_density, render::Scene& scene) {
    scene.surface = std::move(bare);
    if (!by_density) return;
    auto [lo, hi] = std::minmax_element(mesh.density.begin(), mesh.density.end());
    // Adaptive densities span up to 1:100: a log scale shows the whole range.
    const double span = std::log(*hi / *lo);
    for (int v = 0; v < mesh.vertex_count(); ++v)
        scene.surface.colors[v] = sequential(span > 0 ? std::log(mesh.density[v] / *lo) / span : 0.5);
    scene.color_bar.visible = true;
    for (int k = 0; k <= 16; ++k) scene.color_bar.ramp.push_back(sequential(k / 16.0));
    scene.color_bar.low = *lo;
    scene.color_bar.high = *hi;
    scene.color_bar.log_scale = true;
}

std::vector<double> relative_errors(const SceneData& data) {
    const RestrictedPowerDiagram& rpd = *data.rpd;
    const int n = rpd.site_count();
    double uniform = rpd.total_capacity() / n;
    std::vector<double> error(n);
    for (int i = 0; i < n; ++i) {
        double target = data.target_capacity ? (*data.target_capacity)[i] : uniform;
        error[i] = (rpd.capacity[i] - target) / target;
    }
    return error;
}

std::vector<Rgb> cell_colors(const SceneData& data, const SceneStyle& style, render::Scene& scene) {
    const RestrictedPowerDiagram& rpd = *data.rpd;
    const int n = rpd.site_count();
    std::vector<Rgb> colors(n);
    if (style.coloring == CellColoring::CapacityError) {
        std::vector<double> error = relative_errors(data);
        double range = style.error_range;
        if (range <= 0)
            for (double e : error) range = std::max(range, std::abs(e));
        if (range <= 0) range = 1e-12;
        for (int i = 0; i < n; ++i) colors[i] = diverging(error[i] / range);
        scene.color_bar.visible = true;
        for (int k = 0; k <= 16; ++k) scene.color_bar.ramp.push_back(diverging(k / 8.0 - 1));
        scene.color_bar.low = -range;
        scene.color_bar.high = range;
        return colors;
    }
    for (int i = 0; i < n; ++i) {
        switch (style.coloring) {
            case CellColoring::Valence: colors[i] = valence_color(rpd.valence[i]); break;
            case CellColoring::Class: colors[i] = class_color(data.site_class ? (*data.site_class)[i] : 0); break;
            default: colors[i] = random_color(i);
        }
    }
    return colors;
}

bool is_whole_triangle(const RestrictedPowerDiagram& rpd, const CellPiece& piece) {
    if (piece.vertex_count != 3) return false;
    for (int k = 0; k < 3; ++k)
        if (rpd.piece_edge_labels[piece.first_vertex + k] >= 0) return false;
    return true;
}

/// Whole triangles in one cell reuse the mesh's vertices (a vertex lies in
/// one cell, so its colour is that cell's); split triangles get their pieces.
void add_cell_pieces(const SceneData& data, render::TriangleMesh bare, const std::vector<Rgb>& colors,
                     render::Scene& scene) {
    const RestrictedPowerDiagram& rpd = *data.rpd;
    const SurfaceMesh& mesh = *data.mesh;
    // Counted first: grown a push_back at a time, the arrays of a million
    // cells would hold up to twice their size while the scene is alive.
    size_t vertex_count = mesh.positions.size(), index_count = 0;
    for (const CellPiece& piece : rpd.pieces) {
        if (is_whole_triangle(rpd, piece)) index_count += 3;
        else vertex_count += piece.vertex_count, index_count += 3 * std::max(0, piece.vertex_count - 2);
    }
    scene.surface.positions = std::move(bare.positions);  // the mesh's vertices first
    scene.surface.normals = std::move(bare.normals);
    scene.surface.positions.reserve(vertex_count);
    scene.surface.normals.reserve(vertex_count);
    scene.surface.colors.reserve(vertex_count);
    scene.surface.indices.reserve(index_count);
    scene.surface.colors.assign(mesh.positions.size(), {0.7f, 0.7f, 0.7f});
    for (const CellPiece& piece : rpd.pieces) {
        if (is_whole_triangle(rpd, piece)) {
            for (int v : mesh.triangles[piece.triangle]) {
                scene.surface.colors[v] = colors[piece.site];
                scene.surface.indices.push_back(static_cast<std::uint32_t>(v));
            }
            continue;
        }
        Float3 normal = to_float(triangle_normal(mesh, piece.triangle));
        const std::uint32_t first = static_cast<std::uint32_t>(scene.surface.positions.size());
        for (int k = 0; k < piece.vertex_count; ++k) {
            scene.surface.positions.push_back(to_float(rpd.piece_points[piece.first_vertex + k]));
            scene.surface.normals.push_back(normal);
            scene.surface.colors.push_back(colors[piece.site]);
        }
        for (int k = 1; k + 1 < piece.vertex_count; ++k)
            for (std::uint32_t q : {first, first + k, first + k + 1}) scene.surface.indices.push_back(q);
    }
}

void add_cell_boundaries(const RestrictedPowerDiagram& rpd, render::Scene& scene) {
    // Each bisector edge once, from the lower of its two sites.
    auto drawn = [&](const CellPiece& piece, int k) {
        const int label = rpd.piece_edge_labels[piece.first_vertex + k];
        return label >= 0 && label >= piece.site;
    };
    size_t segments = 0;  // counted first, as the pieces are
    for (const CellPiece& piece : rpd.pieces)
        for (int k = 0; k < piece.vertex_count; ++k) segments += drawn(piece, k);
    scene.cell_boundaries.endpoints.reserve(2 * segments);
    for (const CellPiece& piece : rpd.pieces)
        for (int k = 0; k < piece.vertex_count; ++k) {
            if (!drawn(piece, k)) continue;
            int next = k + 1 == piece.vertex_count ? 0 : k + 1;
            scene.cell_boundaries.endpoints.push_back(to_float(rpd.piece_points[piece.first_vertex + k]));
            scene.cell_boundaries.endpoints.push_back(to_float(rpd.piece_points[piece.first_vertex + next]));
        }
}

void add_wireframe(const SurfaceMesh& mesh, render::Scene& scene) {
    // Shared edges once (manifold case), counted first.
    size_t edges = 0;
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) edges += t[k] <= t[(k + 1) % 3];
    scene.wireframe.endpoints.reserve(2 * edges);
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            if (t[k] > t[(k + 1) % 3]) continue;
            scene.wireframe.endpoints.push_back(to_float(mesh.positions[t[k]]));
            scene.wireframe.endpoints.push_back(to_float(mesh.positions[t[(k + 1) % 3]]));
        }
}

/// Feature edges as lines; their corners as orange points, among the sites.
void add_features(const SurfaceMesh& mesh, const FeatureCurves& features, render::Scene& scene) {
    for (const auto& [a, b] : features.edges) {
        scene.feature_curves.endpoints.push_back(to_float(mesh.positions[a]));
        scene.feature_curves.endpoints.push_back(to_float(mesh.positions[b]));
    }
    for (int v : features.corners) {
        scene.points.positions.push_back(to_float(mesh.positions[v]));
        scene.points.colors.push_back({0.95f, 0.45f, 0.05f});
    }
}

}  // namespace

CellColoring parse_coloring(const std::string& name) {
    if (name == "plain") return CellColoring::Plain;
    if (name == "cells") return CellColoring::Cells;
    if (name == "error") return CellColoring::CapacityError;
    if (name == "valence") return CellColoring::Valence;
    if (name == "density") return CellColoring::Density;
    if (name == "class") return CellColoring::Class;
    throw InputError("--color", "unknown colouring '" + name + "' (plain, cells, error, valence, density, class)");
}

render::Scene build_scene(const SceneData& data, const SceneStyle& style) {
    render::Scene scene;
    const SurfaceMesh& mesh = *data.mesh;
    Vec3 lo = mesh.positions[0], hi = lo;
    for (const Vec3& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    scene.bounds_min = to_float(lo);
    scene.bounds_max = to_float(hi);

    render::TriangleMesh bare = bare_mesh(mesh, style.plain_color);
    scene.preview = data.preview_mesh ? bare_mesh(*data.preview_mesh, style.plain_color) : bare;
    bool draw_cells = data.rpd && !data.rpd->pieces.empty() && style.coloring != CellColoring::Plain &&
                      style.coloring != CellColoring::Density;
    if (draw_cells) add_cell_pieces(data, std::move(bare), cell_colors(data, style, scene), scene);
    else add_mesh_surface(mesh, std::move(bare), style.coloring == CellColoring::Density, scene);
    // Cells of n points on area A are about sqrt(A / n) across.
    const double area = surface_area(mesh);
    if (data.rpd) {
        add_cell_boundaries(*data.rpd, scene);
        scene.cell_boundaries.spacing = float(std::sqrt(area / std::max(1, data.rpd->site_count())));
    }
    add_wireframe(mesh, scene);
    scene.wireframe.spacing = float(std::sqrt(2 * area / std::max<size_t>(1, mesh.triangles.size())));
    if (data.features) add_features(mesh, *data.features, scene);
    if (data.sites) {
        scene.points.positions.reserve(scene.points.positions.size() + data.sites->size());
        scene.points.colors.reserve(scene.points.colors.size() + data.sites->size());
        for (size_t i = 0; i < data.sites->size(); ++i) {
            scene.points.positions.push_back(to_float((*data.sites)[i]));
            const bool pinned = data.pinned && i < data.pinned->size() && (*data.pinned)[i];
            scene.points.colors.push_back(pinned ? render::Rgb{0.85f, 0.1f, 0.1f} : render::Rgb{0.12f, 0.12f, 0.14f});
        }
    }
    if (data.sites && !data.sites->empty()) scene.points.spacing = float(std::sqrt(area / data.sites->size()));
    return scene;
}

}  // namespace ccbn::scene
