#pragma once
// A mesh with its per-vertex density as binary PLY (vertex x y z density as
// doubles, triangle faces), which load_mesh reads back with the density.
#include <string>

#include "mesh/surface_mesh.h"

namespace ccbn {

/// Written atomically. \throw OutputError naming the path.
void write_mesh_with_density(const SurfaceMesh& mesh, const std::string& path);

}  // namespace ccbn
