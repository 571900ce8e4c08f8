#include "io/mesh_ply_writer.h"

#include <cstdint>

#include "io/binary_writing.h"
#include "io/triangle_mesh_writer.h"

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
    write_triangle_mesh(out, MeshFileFormat::Off, mesh.positions, mesh.triangles);
}

}  // namespace ccbn
