#include "scene/remesh_scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "remesh/triangle_quality.h"
#include "scene/colormaps.h"
#include "scene/scene_builder.h"
#include "util/errors.h"

namespace ccbn::scene {
namespace {

using render::Float3;

Float3 to_float(const Vec3& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

}  // namespace

RemeshColoring parse_remesh_coloring(const std::string& name) {
    if (name == "plain") return RemeshColoring::Plain;
    if (name == "angle") return RemeshColoring::MinAngle;
    if (name == "valence") return RemeshColoring::Valence;
    throw InputError("--color", "unknown mesh colouring '" + name + "' (plain, angle, valence)");
}

// Three vertices of its own per triangle: flat normals, and a colour per triangle.
render::Scene build_remesh_scene(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                                 RemeshColoring coloring, const SurfaceMesh* preview) {
    render::Scene scene;
    if (positions.empty()) return scene;
    Vec3 lo = positions[0], hi = lo;
    for (const Vec3& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    scene.bounds_min = to_float(lo);
    scene.bounds_max = to_float(hi);
    const std::vector<int> valence =
        coloring == RemeshColoring::Valence ? vertex_valences(static_cast<int>(positions.size()), triangles) : std::vector<int>();
    const render::Rgb plain{0.78f, 0.78f, 0.80f};
    for (const Triangle& t : triangles) {
        const Vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
        Vec3 n = (b - a).cross(c - a);
        n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 0, 1);
        // Red at 0 degrees through to blue at 60 (equilateral).
        const render::Rgb by_angle = diverging(std::max(-1.0, 1 - smallest_angle(a, b, c) / 30));
        for (int v : t) {
            scene.surface.indices.push_back(static_cast<std::uint32_t>(scene.surface.positions.size()));
            scene.surface.positions.push_back(to_float(positions[v]));
            scene.surface.normals.push_back(to_float(n));
            scene.surface.colors.push_back(coloring == RemeshColoring::MinAngle ? by_angle
                                           : coloring == RemeshColoring::Valence ? valence_color(valence[v])
                                                                                  : plain);
        }
        for (int k = 0; k < 3; ++k) {
            if (t[k] > t[(k + 1) % 3]) continue;  // shared edges once (an oriented manifold's)
            scene.wireframe.endpoints.push_back(to_float(positions[t[k]]));
            scene.wireframe.endpoints.push_back(to_float(positions[t[(k + 1) % 3]]));
        }
    }
    double area = 0;
    for (const Triangle& t : triangles)
        area += 0.5 * (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]).norm();
    scene.wireframe.spacing = float(std::sqrt(2 * area / std::max<size_t>(1, triangles.size())));
    scene.points.spacing = float(std::sqrt(area / positions.size()));
    scene.preview = preview ? bare_mesh(*preview, plain) : scene.surface;
    for (const Vec3& p : positions) {
        scene.points.positions.push_back(to_float(p));
        scene.points.colors.push_back({0.12f, 0.12f, 0.14f});
    }
    if (coloring == RemeshColoring::MinAngle) {
        scene.color_bar.visible = true;
        for (int k = 0; k <= 16; ++k) scene.color_bar.ramp.push_back(diverging(1 - k / 8.0));
        scene.color_bar.low = 0;
        scene.color_bar.high = 60;
    }
    return scene;
}

}  // namespace ccbn::scene
