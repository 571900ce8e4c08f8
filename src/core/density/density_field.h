#pragma once
// The sampling density on a mesh, per vertex: uniform, adaptive to the local
// feature size (rho = 1/lfs^2, paper Section 4 and NOTES.md), adaptive to the
// curvature (rho = (k1^2 + k2^2) / 2), or read from a file.
//
// Adaptive densities are smoothed over the one-ring and clamped so that
// rho_max / rho_min <= ratio (robustly: the top is the 99th percentile), then
// scaled to a mean of 1 over the area.
#include <string>
#include <vector>

#include "mesh/mesh_loader.h"
#include "mesh/surface_mesh.h"

namespace ccbn {

enum class DensityMode { AsLoaded, Uniform, Lfs, Curvature, File };

struct DensitySpec {
    DensityMode mode = DensityMode::AsLoaded;  ///< the PLY `density` property, or 1
    std::string file;                          ///< DensityMode::File
    double ratio = 100;                        ///< bound on rho_max / rho_min (adaptive modes)
    int smoothing_passes = 2;
};

/// "" (as loaded), "uniform", "lfs", "curvature", "lfs:50" / "curvature:50"
/// (with a ratio), or a file path. \throw InputError("--density", ...).
DensitySpec parse_density_spec(const std::string& text);

/// Replaces mesh.density according to spec. Returns a note for the user
/// when the mode could not adapt ("" otherwise): a mesh in one plane has no
/// medial axis, an infinite lfs, and gets the uniform density.
/// \throw InputError for a bad file.
std::string apply_density(SurfaceMesh& mesh, const DensitySpec& spec);

/// The mesh at `path` with the density `spec` names (a file read with the
/// mesh, or computed on it); `note` gets apply_density's note.
/// \throw InputError naming the file and the reason.
LoadedMesh load_mesh_with_density(const std::string& path, const DensitySpec& spec, std::string& note);

/// (k1^2 + k2^2) / 2 = 2 H^2 - K per vertex, from the cotangent Laplacian
/// (H) and the angle defect (K); boundary vertices take their neighbours' mean.
std::vector<double> squared_curvature(const SurfaceMesh& mesh);

/// Smooths (one-ring means), clamps to the ratio and scales to mean 1.
std::vector<double> bounded_density(const SurfaceMesh& mesh, std::vector<double> raw, double ratio, int passes);

}  // namespace ccbn
