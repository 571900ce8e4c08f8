#pragma once
// A remesh (or any triangle mesh) as a scene, coloured by how good its
// triangles are: each triangle by its smallest angle, or each vertex by
// its valence. No GL here.
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"
#include "render/scene.h"

namespace ccbn::scene {

enum class RemeshColoring { Plain, MinAngle, Valence };

/// "plain", "angle", "valence". \throw InputError for another name.
RemeshColoring parse_remesh_coloring(const std::string& name);

/// Flat-shaded triangles, the edges as the wireframe, the vertices as points.
/// `preview`: the coarse copy shown while the camera moves (preview_mesh);
/// without it the triangles themselves.
render::Scene build_remesh_scene(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                                 RemeshColoring coloring, const SurfaceMesh* preview = nullptr);

}  // namespace ccbn::scene
