#pragma once
// A small reader for the vertex element of PLY files: every scalar property
// of the vertices, as doubles, by name. Faces and other elements are skipped.
#include <map>
#include <string>
#include <vector>

namespace ccbn {

struct PlyVertices {
    size_t count = 0;
    std::map<std::string, std::vector<double>> properties;
};

/// \throw InputError naming `path` for a malformed header or truncated data.
PlyVertices read_ply_vertices(const std::string& path);

}  // namespace ccbn
