#include "mesh/mesh_edges.h"

namespace ccbn {

std::map<MeshEdge, std::vector<int>> edge_triangles(const SurfaceMesh& mesh) {
    std::map<MeshEdge, std::vector<int>> edges;
    for (int t = 0; t < mesh.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k) edges[mesh_edge(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])].push_back(t);
    return edges;
}

}  // namespace ccbn
