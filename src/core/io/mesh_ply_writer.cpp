#include "io/mesh_ply_writer.h"

#include <cstdint>
#include <cstdio>

#include "io/binary_writing.h"

namespace ccbn {

void write_mesh_with_density(const SurfaceMesh& mesh, std::ostream& out) {
    out << "ply\nformat binary_little_endian 1.0\ncomment ccbn mesh with sampling density\n"
        << "element vertex " << mesh.vertex_count()
        << "\nproperty double x\nproperty double y\nproperty double z\nproperty double density\n"
        << "element face " << mesh.triangle_count() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (int v = 0; v < mesh.vertex_count(); ++v) {
        for (int a = 0; a < 3; ++a) write_raw<double>(out, mesh.positions[v][a]);
        write_raw<double>(out, mesh.density[v]);
    }
    for (const Triangle& t : mesh.triangles) {
        write_raw<std::uint8_t>(out, 3);
        for (int k = 0; k < 3; ++k) write_raw<std::int32_t>(out, t[k]);
    }
}

void write_mesh_off(const SurfaceMesh& mesh, std::ostream& out) {
    char line[128];
    out << "OFF\n" << mesh.vertex_count() << ' ' << mesh.triangle_count() << " 0\n";
    for (const Vec3& p : mesh.positions) {
        const int length = std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
        out.write(line, length);
    }
    for (const Triangle& t : mesh.triangles) {
        const int length = std::snprintf(line, sizeof line, "3 %d %d %d\n", t[0], t[1], t[2]);
        out.write(line, length);
    }
}

}  // namespace ccbn
