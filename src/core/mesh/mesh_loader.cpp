#include "mesh/mesh_loader.h"

// GCC 12 flags OpenMesh's property containers (instantiated here) with a false
// -Wmaybe-uninitialized; the warning is about library code, not ours.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "mesh/off_header_fix.h"
#include "util/errors.h"

namespace ccbn {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

std::string lowercase_extension(const std::string& path) {
    size_t dot = path.find_last_of('.');
    size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

std::string read_whole_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open the file (missing or unreadable)");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// OpenMesh reports problems on its own error stream; keep them out of the
/// user's console (our own message names the file and the reason).
/// (Connecting omerr to a string stream instead leaks in OpenMesh 9.)
class OpenMeshSilence {
public:
    OpenMeshSilence() { omerr().disable(); }
    ~OpenMeshSilence() { omerr().enable(); }
};

void read_with_openmesh(const std::string& path, const std::string& ext, PolyMesh& mesh, OpenMesh::IO::Options& options) {
    OpenMeshSilence silence;
    bool ok = false;
    if (ext == "off") {
        std::istringstream text(normalize_off_text(read_whole_file(path), path));
        ok = OpenMesh::IO::read_mesh(mesh, text, ".off", options);
    } else {
        read_whole_file(path);  // distinguishes "missing" from "malformed"
        ok = OpenMesh::IO::read_mesh(mesh, path, options);
    }
    if (!ok) throw InputError(path, "cannot read the file as " + ext + " (malformed or unsupported variant)");
}

std::vector<double> ply_density(PolyMesh& mesh) {
    std::vector<double> density;
    OpenMesh::VPropHandleT<double> as_double;
    OpenMesh::VPropHandleT<float> as_float;
    bool has_double = mesh.get_property_handle(as_double, "density");
    bool has_float = !has_double && mesh.get_property_handle(as_float, "density");
    if (!has_double && !has_float) return density;
    for (auto v : mesh.vertices())
        density.push_back(has_double ? mesh.property(as_double, v) : double(mesh.property(as_float, v)));
    return density;
}

LoadedMesh to_surface_mesh(const PolyMesh& mesh) {
    LoadedMesh loaded;
    SurfaceMesh& out = loaded.mesh;
    out.positions.reserve(mesh.n_vertices());
    for (auto v : mesh.vertices()) {
        const auto& p = mesh.point(v);
        out.positions.emplace_back(p[0], p[1], p[2]);
    }
    for (auto f : mesh.faces()) {
        std::vector<int> corners;
        for (auto v : mesh.fv_range(f)) corners.push_back(v.idx());
        if (corners.size() > 3) ++loaded.polygons_triangulated;
        for (size_t k = 1; k + 1 < corners.size(); ++k)  // fan: exact for the convex faces files hold
            out.triangles.push_back({corners[0], corners[k], corners[k + 1]});
    }
    return loaded;
}

void check_density(const std::vector<double>& density, const std::string& source) {
    for (size_t v = 0; v < density.size(); ++v)
        if (!std::isfinite(density[v]) || density[v] <= 0)
            throw InputError(source, "density of vertex " + std::to_string(v) + " is not a positive finite number");
}

}  // namespace

std::vector<double> load_density_file(const std::string& path, int vertex_count) {
    std::istringstream in(read_whole_file(path));
    std::vector<double> density;
    std::string token;
    while (in >> token) {
        char* end = nullptr;
        double value = std::strtod(token.c_str(), &end);
        if (*end != '\0') throw InputError(path, "'" + token + "' is not a number");
        density.push_back(value);
    }
    if (static_cast<int>(density.size()) != vertex_count)
        throw InputError(path, "has " + std::to_string(density.size()) + " density values but the mesh has " +
                                   std::to_string(vertex_count) + " vertices");
    check_density(density, path);
    return density;
}

void validate_mesh(const SurfaceMesh& mesh, const std::string& source) {
    if (mesh.triangles.empty()) throw InputError(source, "the mesh has no faces");
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        if (!mesh.positions[v].allFinite())
            throw InputError(source, "vertex " + std::to_string(v) + " has a non-finite coordinate");
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int index : mesh.triangles[t])
            if (index < 0 || index >= mesh.vertex_count())
                throw InputError(source, "face " + std::to_string(t) + " refers to a vertex out of range");
    if (mesh.density.size() != mesh.positions.size()) throw InputError(source, "density count differs from vertex count");
    check_density(mesh.density, source);
    if (!(surface_area(mesh) > 0)) throw InputError(source, "the mesh has zero total area");
}

LoadedMesh load_mesh(const std::string& path, const std::string& density_path) {
    std::string ext = lowercase_extension(path);
    if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
        throw InputError(path, "unknown mesh format '" + ext + "' (expected .off, .obj, .ply or .stl)");

    PolyMesh mesh;
    OpenMesh::IO::Options options;
    options += OpenMesh::IO::Options::Custom;
    read_with_openmesh(path, ext, mesh, options);

    LoadedMesh loaded = to_surface_mesh(mesh);
    std::vector<double> density = ply_density(mesh);
    if (!density.empty()) check_density(density, path + " (property density)");
    if (!density_path.empty()) density = load_density_file(density_path, loaded.mesh.vertex_count());
    if (density.empty()) density.assign(loaded.mesh.positions.size(), 1.0);
    loaded.mesh.density = std::move(density);

    validate_mesh(loaded.mesh, path);
    loaded.topology = analyze_topology(loaded.mesh);
    order_spatially(loaded.mesh);
    return loaded;
}

}  // namespace ccbn
