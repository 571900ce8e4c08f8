#pragma once
// A mesh with its per-vertex density as binary PLY (vertex x y z density as
// doubles, triangle faces), which load_mesh reads back with the density.
#include <ostream>

#include "mesh/surface_mesh.h"

namespace ccbn {

/// The file's bytes.
void write_mesh_with_density(const SurfaceMesh& mesh, std::ostream& out);

/// The mesh as OFF text, 17 significant digits (the doubles read back exactly).
void write_mesh_off(const SurfaceMesh& mesh, std::ostream& out);

}  // namespace ccbn
