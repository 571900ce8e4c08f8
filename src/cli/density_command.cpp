#include "density_command.h"

#include <algorithm>
#include <iostream>

#include "cli_common.h"
#include "io/mesh_ply_writer.h"
#include "util/errors.h"

namespace ccbn::cli {
namespace {

struct DensityArguments {
    std::string mesh, mode = "lfs", output;
};

void run_density(const DensityArguments& args) {
    if (args.output.size() < 4 || args.output.compare(args.output.size() - 4, 4, ".ply") != 0)
        throw OutputError(args.output, "the density is written as a PLY mesh: use a .ply name");
    OutputFiles outputs;
    add_inputs(outputs, args.mesh, args.mode);
    outputs.add(args.output, "-o");
    LoadedMesh loaded = load_mesh_with_density(args.mesh, args.mode);
    outputs.write(args.output, [&](std::ostream& out) { write_mesh_with_density(loaded.mesh, out); });
    outputs.commit();
    auto [lo, hi] = std::minmax_element(loaded.mesh.density.begin(), loaded.mesh.density.end());
    std::cerr << "ccbn: density " << args.mode << " on " << loaded.mesh.vertex_count() << " vertices, from " << *lo
              << " to " << *hi << " (ratio " << *hi / *lo << "), mean 1 over the area -> " << args.output << '\n';
}

}  // namespace

void add_density_command(CLI::App& app) {
    auto args = std::make_shared<DensityArguments>();
    CLI::App* cmd = app.add_subcommand("density", "Write the sampling density per vertex (PLY mesh, property density)");
    cmd->add_option("mesh", args->mesh, "Mesh file")->required();
    cmd->add_option("--mode", args->mode, kDensityHelp);
    cmd->add_option("-o,--output", args->output, "PLY file to write (the mesh with vertex property density)")
        ->required();
    cmd->callback([args] { run_density(*args); });
}

}  // namespace ccbn::cli
