#pragma once
// Turns core results (mesh, sites, restricted power diagram) into the plain
// coloured geometry the renderer draws. No GL here.
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"
#include "features/feature_curves.h"
#include "render/scene.h"
#include "rpd/restricted_power_diagram.h"

namespace ccbn::scene {

enum class CellColoring { Plain, Cells, CapacityError, Valence, Density, Class };

/// "plain", "cells", "error", "valence", "density", "class".
/// \throw InputError for an unknown name.
CellColoring parse_coloring(const std::string& name);

struct SceneStyle {
    CellColoring coloring = CellColoring::Cells;
    double error_range = 0;  ///< symmetric range of the error map; 0: from the data
    render::Rgb plain_color{0.78f, 0.78f, 0.80f};
};

struct SceneData {
    const SurfaceMesh* mesh = nullptr;
    const std::vector<Vec3>* sites = nullptr;             ///< optional
    const RestrictedPowerDiagram* rpd = nullptr;          ///< optional; needs keep_geometry for cells
    const std::vector<double>* target_capacity = nullptr; ///< optional; uniform if absent
    const std::vector<int>* site_class = nullptr;         ///< optional
    const std::vector<char>* pinned = nullptr;            ///< optional: pinned sites are drawn red
    const FeatureCurves* features = nullptr;              ///< optional: curves as lines, corners as points
    /// Optional: the coarse copy of the mesh (preview_mesh) shown while the
    /// camera moves; without it the mesh itself.
    const SurfaceMesh* preview_mesh = nullptr;
};

render::Scene build_scene(const SceneData& data, const SceneStyle& style);

/// The mesh itself, plainly shaded with smooth normals: the start of every
/// surface (whose first vertices are the mesh's), and the preview.
render::TriangleMesh bare_mesh(const SurfaceMesh& mesh, const render::Rgb& color);

}  // namespace ccbn::scene
