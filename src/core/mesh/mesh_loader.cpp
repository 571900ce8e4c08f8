#include "mesh/mesh_loader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/input_file.h"
#include "io/mesh_formats.h"
#include "io/text_lines.h"
#include "mesh/polygon_triangulation.h"
#include "util/errors.h"
#include "util/lowercase.h"
#include "util/parse_number.h"

namespace ccbn {
namespace {

std::string lowercase_extension(const std::string& path) {
    size_t dot = path.find_last_of('.');
    size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    return lowercase(path.substr(dot + 1));
}

bool only_whitespace(std::string_view bytes) {
    return std::all_of(bytes.begin(), bytes.end(), [](unsigned char c) { return std::isspace(c); });
}

PolygonSoup read_soup(const std::string& path, const std::string& ext, std::string_view bytes) {
    if (only_whitespace(without_byte_order_mark(bytes))) throw InputError(path, "the file is empty");
    if (ext == "off") return read_off(bytes, path);
    if (ext == "obj") return read_obj(bytes, path);
    if (ext == "ply") return read_ply_mesh(bytes, path);
    return read_stl(bytes, path);
}

LoadedMesh to_surface_mesh(PolygonSoup& soup, const std::string& path) {
    LoadedMesh loaded;
    SurfaceMesh& out = loaded.mesh;
    out.positions = std::move(soup.positions);
    out.triangles.reserve(soup.corners.size() / 3);
    for (int f = 0; f < soup.face_count(); ++f) {
        const int first = soup.face_start[f], count = soup.face_start[f + 1] - first;
        if (count > 3) ++loaded.polygons_triangulated;
        if (!triangulate_polygon(out.positions, soup.corners.data() + first, count, out.triangles))
            throw InputError(path, "face " + std::to_string(f) + ": the polygon crosses itself (no triangulation)");
    }
    return loaded;
}

void check_density(const std::vector<double>& density, const std::string& source) {
    for (size_t v = 0; v < density.size(); ++v)
        if (!std::isfinite(density[v]) || density[v] <= 0)
            throw InputError(source, "density of vertex " + std::to_string(v) + " is not a positive finite number");
}

std::string number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

void check_coordinates(const SurfaceMesh& mesh, const std::string& source) {
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const Vec3& p = mesh.positions[v];
        if (!p.allFinite()) throw InputError(source, "vertex " + std::to_string(v) + " has a non-finite coordinate");
        if (p.cwiseAbs().maxCoeff() > kMaxCoordinate)
            throw InputError(source, "vertex " + std::to_string(v) + ": coordinate " + number(p.cwiseAbs().maxCoeff()) +
                                         " is beyond +-" + number(kMaxCoordinate) +
                                         ", where squared distances leave the range of a double (scale the mesh)");
    }
    const double extent = bounding_diagonal(mesh);
    if (extent < kMinExtent)
        throw InputError(source, "the mesh's extent " + number(extent) + " is below " + number(kMinExtent) +
                                     ", where squared distances leave the range of a double (scale the mesh)");
}

}  // namespace

std::vector<double> load_density_file(const std::string& path, int vertex_count) {
    const InputBytes file(path);
    TextLines lines(without_byte_order_mark(file.view()), '#');
    std::vector<double> density;
    std::string_view line;
    while (lines.next(line)) {
        LineTokens tokens(line);
        for (std::string_view token = tokens.next(); !token.empty(); token = tokens.next()) {
            const std::optional<double> value = parse_real(token);
            if (!value)
                throw InputError(path, line_prefix(lines.line_number()) + "'" + std::string(token) + "' is not a number");
            if (density.size() == static_cast<size_t>(vertex_count))
                throw InputError(path, line_prefix(lines.line_number()) + "more density values than the mesh's " +
                                           std::to_string(vertex_count) + " vertices");
            density.push_back(*value);
        }
    }
    if (static_cast<int>(density.size()) != vertex_count)
        throw InputError(path, "has " + std::to_string(density.size()) + " density values but the mesh has " +
                                   std::to_string(vertex_count) + " vertices");
    check_density(density, path);
    return density;
}

void validate_mesh(const SurfaceMesh& mesh, const std::string& source) {
    if (mesh.triangles.empty()) throw InputError(source, "the mesh has no faces");
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int index : mesh.triangles[t])
            if (index < 0 || index >= mesh.vertex_count())
                throw InputError(source, "face " + std::to_string(t) + " refers to a vertex out of range");
    check_coordinates(mesh, source);
    if (mesh.density.size() != mesh.positions.size()) throw InputError(source, "density count differs from vertex count");
    check_density(mesh.density, source);
    const double area = surface_area(mesh);
    if (!(area > 0)) throw InputError(source, "the mesh has zero total area (every face is degenerate)");
    if (!std::isfinite(area) || !std::isfinite(density_integral(mesh)))
        throw InputError(source, "the mesh's area or mass overflows a double (scale the mesh or the density)");
}

LoadedMesh load_mesh(const std::string& path, const std::string& density_path) {
    const InputBytes file(path);  // first: "missing" and "a directory" come before the format
    const std::string ext = lowercase_extension(path);
    if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
        throw InputError(path, "unknown mesh format '" + ext + "' (expected .off, .obj, .ply or .stl)");

    PolygonSoup soup = read_soup(path, ext, file.view());
    std::vector<double> density = std::move(soup.density);
    LoadedMesh loaded = to_surface_mesh(soup, path);
    if (!density.empty()) check_density(density, path + " (property density)");
    if (!density_path.empty()) density = load_density_file(density_path, loaded.mesh.vertex_count());
    loaded.density_from_file = !density.empty();
    if (density.empty()) density.assign(loaded.mesh.positions.size(), 1.0);
    loaded.mesh.density = std::move(density);

    validate_mesh(loaded.mesh, path);
    order_spatially(loaded.mesh);
    return loaded;
}

}  // namespace ccbn
