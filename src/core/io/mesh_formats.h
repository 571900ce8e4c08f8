#pragma once
// Strict readers of the mesh formats ccbn takes: OFF, OBJ, PLY, STL. Each
// turns the bytes of a file into a polygon soup with the coordinates as
// the file holds them (decimal text read as the nearest double, binary
// float and double as stored), or throws one line naming the file, where in
// it and what is wrong. Nothing is repaired, merged or dropped, except STL's
// repeated corners, which are one vertex each (STL has no vertex list).
#include <string>
#include <string_view>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct PolygonSoup {
    std::vector<Vec3> positions;
    std::vector<int> corners;              ///< the faces' vertex indices, face after face
    std::vector<int> face_start = {0};     ///< face f: corners[face_start[f] .. face_start[f + 1])
    std::vector<double> density;           ///< the PLY vertex property `density`; empty if absent

    int face_count() const { return static_cast<int>(face_start.size()) - 1; }
    void end_face() { face_start.push_back(static_cast<int>(corners.size())); }
};

/// \throw InputError naming `path` and the reason.
PolygonSoup read_off(std::string_view text, const std::string& path);
PolygonSoup read_obj(std::string_view text, const std::string& path);
PolygonSoup read_ply_mesh(std::string_view bytes, const std::string& path);
PolygonSoup read_stl(std::string_view bytes, const std::string& path);

}  // namespace ccbn
