#pragma once
// Pieces every subcommand of the command line shares.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <tbb/global_control.h>
#include <vector>

#include "io/point_set_io.h"
#include "mesh/mesh_loader.h"
#include "util/output_files.h"

namespace ccbn::cli {

/// The check of a point-count option (-n, --random): point_count_text_problem,
/// before CLI11 converts the value (which would refuse a count past int's
/// range as "could not convert", without the reason).
CLI::Validator point_count_check();

/// Limits TBB to `threads` workers for the life of the object (0: all cores).
std::unique_ptr<tbb::global_control> limit_threads(int threads);

/// Sites for a run: from a file, or `random` points on the surface with
/// (optionally) random small weights of the order of 1/10 the cell area.
PointSet sites_for_run(const SurfaceMesh& mesh, const std::string& points_path, int random, unsigned long seed,
                       bool random_weights);

inline constexpr const char* kDensityHelp =
    "Sampling density: uniform, lfs[:RATIO], curvature[:RATIO] (rho_max/rho_min, default 100) or a file of one "
    "value per vertex (default: the PLY property density, or 1)";

/// The mesh with the density a --density option names: empty (the PLY
/// property or 1), uniform, lfs[:RATIO], curvature[:RATIO] or a file.
LoadedMesh load_mesh_with_density(const std::string& path, const std::string& density);

/// Declares the files a run reads (the mesh, a density file, a feature
/// file), so that no output can replace one of them.
void add_inputs(OutputFiles& outputs, const std::string& mesh, const std::string& density,
                const std::string& features = "");

/// Peak resident memory of this process, in MiB.
double peak_memory_mib();

double median(std::vector<double> values);

}  // namespace ccbn::cli
