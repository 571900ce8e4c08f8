#pragma once
// A triangle mesh (a remesh) as a file every mesh tool reads: binary PLY
// with double coordinates, or OFF and OBJ text with 17 significant digits,
// so that the coordinates read back are the ones written.
#include <ostream>
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

enum class MeshFileFormat { Ply, Off, Obj };

/// From the extension: .ply, .off or .obj. \throw OutputError naming the path otherwise.
MeshFileFormat mesh_format_for(const std::string& path);

void write_triangle_mesh(std::ostream& out, MeshFileFormat format, const std::vector<Vec3>& positions,
                         const std::vector<Triangle>& triangles);

}  // namespace ccbn
