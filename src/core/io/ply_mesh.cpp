// A PLY file as a mesh: the vertex element's x, y, z (any scalar type) and
// optional density (any scalar type), the face element's vertex_indices (or
// vertex_index) list of integers. Other elements and properties are skipped.
#include <cmath>

#include "io/mesh_formats.h"
#include "io/ply_format.h"
#include "util/errors.h"

namespace ccbn {
namespace {

const PlyScalarColumn& coordinate(const PlyElementData& vertices, const char* axis, const std::string& path) {
    const PlyScalarColumn* column = vertices.scalar(axis);
    if (!column) {
        const bool as_list = vertices.list(axis) != nullptr;
        throw InputError(path, std::string("element vertex: property ") + axis +
                                   (as_list ? " is a list, not a scalar" : " is missing"));
    }
    return *column;
}

const PlyListColumn& face_indices(const PlyElementData& faces, const std::string& path) {
    const PlyListColumn* list = faces.list("vertex_indices");
    if (!list) list = faces.list("vertex_index");
    if (!list) throw InputError(path, "element face: no list property vertex_indices");
    if (!is_integer(list->type))
        throw InputError(path, "element face: property " + list->name + " has type " + to_string(list->type) +
                                   "; vertex indices must be integers");
    return *list;
}

}  // namespace

PolygonSoup read_ply_mesh(std::string_view bytes, const std::string& path) {
    const PlyData ply = read_ply(bytes, path);
    const PlyElementData* vertices = ply.element("vertex");
    if (!vertices) throw InputError(path, "the PLY file has no vertex element");
    if (vertices->count > static_cast<size_t>(INT32_MAX))
        throw InputError(path, "more vertices than ccbn can index (2^31 - 1)");
    const int vertex_count = static_cast<int>(vertices->count);
    const PlyScalarColumn* axes[3] = {&coordinate(*vertices, "x", path), &coordinate(*vertices, "y", path),
                                      &coordinate(*vertices, "z", path)};

    PolygonSoup soup;
    soup.positions.resize(vertex_count);
    for (int v = 0; v < vertex_count; ++v)
        for (int axis = 0; axis < 3; ++axis) {
            const double value = axes[axis]->values[v];
            if (!std::isfinite(value))
                throw InputError(path, "element vertex " + std::to_string(v) + ": property " + axes[axis]->name +
                                           " is not a finite number");
            soup.positions[v][axis] = value;
        }
    if (const PlyScalarColumn* density = vertices->scalar("density")) soup.density = density->values;

    const PlyElementData* faces = ply.element("face");
    if (!faces) throw InputError(path, "the PLY file has no face element (a point cloud is not a mesh)");
    const PlyListColumn& list = face_indices(*faces, path);
    soup.corners.reserve(list.values.size());
    for (size_t f = 0; f < faces->count; ++f) {
        const size_t corners = list.start[f + 1] - list.start[f];
        if (corners < 3)
            throw InputError(path, "element face " + std::to_string(f) + ": " + std::to_string(corners) +
                                       " corners (a face needs at least 3)");
        for (size_t k = list.start[f]; k < list.start[f + 1]; ++k) {
            const double index = list.values[k];
            if (index < 0 || index >= vertex_count)
                throw InputError(path, "element face " + std::to_string(f) + ": refers to vertex " +
                                           std::to_string(static_cast<long long>(index)) + " but the file has " +
                                           std::to_string(vertex_count) + " vertices");
            soup.corners.push_back(static_cast<int>(index));
        }
        soup.end_face();
    }
    return soup;
}

}  // namespace ccbn
