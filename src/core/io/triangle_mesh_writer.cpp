#include "io/triangle_mesh_writer.h"

#include <cstdint>
#include <cstdio>

#include "io/binary_writing.h"
#include "util/errors.h"

namespace ccbn {
namespace {

bool ends_with(const std::string& s, const char* suffix) {
    const std::string end(suffix);
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

void write_ply(std::ostream& out, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
    out << "ply\nformat binary_little_endian 1.0\ncomment ccbn remesh\nelement vertex " << positions.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& p : positions)
        for (int a = 0; a < 3; ++a) write_raw<double>(out, p[a]);
    for (const Triangle& t : triangles) {
        write_raw<std::uint8_t>(out, 3);
        for (int k = 0; k < 3; ++k) write_raw<std::int32_t>(out, t[k]);
    }
}

// OFF and OBJ differ in the header, the line prefixes and OBJ's 1-based indices.
void write_text(std::ostream& out, bool obj, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
    char line[128];
    if (obj) out << "# ccbn remesh\n";
    else out << "OFF\n" << positions.size() << ' ' << triangles.size() << " 0\n";
    const char* vertex = obj ? "v %.17g %.17g %.17g\n" : "%.17g %.17g %.17g\n";
    for (const Vec3& p : positions) out.write(line, std::snprintf(line, sizeof line, vertex, p.x(), p.y(), p.z()));
    const int base = obj ? 1 : 0;
    const char* face = obj ? "f %d %d %d\n" : "3 %d %d %d\n";
    for (const Triangle& t : triangles)
        out.write(line, std::snprintf(line, sizeof line, face, t[0] + base, t[1] + base, t[2] + base));
}

}  // namespace

MeshFileFormat mesh_format_for(const std::string& path) {
    if (ends_with(path, ".ply")) return MeshFileFormat::Ply;
    if (ends_with(path, ".off")) return MeshFileFormat::Off;
    if (ends_with(path, ".obj")) return MeshFileFormat::Obj;
    throw OutputError(path, "a mesh is written as .ply, .off or .obj");
}

void write_triangle_mesh(std::ostream& out, MeshFileFormat format, const std::vector<Vec3>& positions,
                         const std::vector<Triangle>& triangles) {
    if (format == MeshFileFormat::Ply) write_ply(out, positions, triangles);
    else write_text(out, format == MeshFileFormat::Obj, positions, triangles);
}

}  // namespace ccbn
