// ccbn subdivide: large test meshes made reproducibly from real ones.
#include "subdivide_command.h"

#include <iostream>

#include "cli_common.h"
#include "io/mesh_ply_writer.h"
#include "mesh/mesh_subdivision.h"
#include "util/errors.h"

namespace ccbn::cli {
namespace {

struct SubdivideArguments {
    std::string mesh, output;
    int levels = 1;
};

void run_subdivide(const SubdivideArguments& args) {
    if (args.levels < 0 || args.levels > 6) throw InputError("--levels", "must be 0 to 6 (4^6 times the triangles)");
    const bool off = args.output.size() >= 4 && args.output.compare(args.output.size() - 4, 4, ".off") == 0;
    const bool ply = args.output.size() >= 4 && args.output.compare(args.output.size() - 4, 4, ".ply") == 0;
    if (!off && !ply) throw OutputError(args.output, "the mesh is written as .ply (binary, with density) or .off");
    OutputFiles outputs;
    outputs.add_input(args.mesh);
    outputs.add(args.output, "-o");
    const LoadedMesh loaded = load_mesh(args.mesh);
    const SurfaceMesh mesh = subdivided(loaded.mesh, args.levels);
    outputs.write(args.output, [&](std::ostream& out) {
        if (off) write_mesh_off(mesh, out);
        else write_mesh_with_density(mesh, out);
    });
    outputs.commit();
    std::cerr << "ccbn: " << mesh.vertex_count() << " vertices, " << mesh.triangle_count() << " triangles -> "
              << args.output << '\n';
}

}  // namespace

void add_subdivide_command(CLI::App& app) {
    auto args = std::make_shared<SubdivideArguments>();
    CLI::App* cmd = app.add_subcommand("subdivide", "Split every triangle into four, --levels times (large test meshes)");
    cmd->add_option("mesh", args->mesh, "Mesh file")->required();
    cmd->add_option("--levels", args->levels, "Rounds of 1-to-4 splits");
    cmd->add_option("-o,--output", args->output, ".ply (binary, with the density) or .off")->required();
    cmd->callback([args] { run_subdivide(*args); });
}

}  // namespace ccbn::cli
