#pragma once
// Reading meshes from OFF, OBJ, PLY and STL (the strict readers of
// io/mesh_formats.h) into a SurfaceMesh, with the checks that turn bad files
// into one-line errors. The coordinates are the file's own numbers.
#include <string>

#include "mesh/mesh_topology.h"
#include "mesh/surface_mesh.h"

namespace ccbn {

/// (The topology counts are analyze_topology(mesh), for those who show them:
/// at a million faces they take a third of a load.)
struct LoadedMesh {
    SurfaceMesh mesh;
    int polygons_triangulated = 0;  ///< input faces with more than three corners
    bool density_from_file = false; ///< the PLY property or a density file, not the default 1
};

/// Loads a mesh file; the density is 1 per vertex unless the PLY file carries a
/// vertex property `density` or `density_path` names a text file of one value
/// per vertex.
/// \throw InputError naming the file and the reason (missing, unknown format,
///        malformed, truncated, empty, non-finite or out-of-range coordinates,
///        zero area, self-crossing polygons, bad density).
LoadedMesh load_mesh(const std::string& path, const std::string& density_path = "");

/// Reads one density value per vertex from a text file (whitespace separated).
/// \throw InputError on a count mismatch or a non-positive / non-finite value.
std::vector<double> load_density_file(const std::string& path, int vertex_count);

/// Checks a mesh for the conditions every algorithm relies on: faces, indices
/// in range, finite coordinates within +-kMaxCoordinate and an extent of at
/// least kMinExtent (so that squared distances and second moments stay in
/// the range of a double), positive finite area, density and mass.
/// \throw InputError naming `source`.
void validate_mesh(const SurfaceMesh& mesh, const std::string& source);

inline constexpr double kMaxCoordinate = 1e50;
inline constexpr double kMinExtent = 1e-50;

}  // namespace ccbn
