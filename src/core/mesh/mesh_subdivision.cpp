#include "mesh/mesh_subdivision.h"

#include <unordered_map>

#include "mesh/mesh_topology.h"

namespace ccbn {
namespace {

SurfaceMesh split_once(const SurfaceMesh& mesh) {
    SurfaceMesh out;
    out.positions = mesh.positions;
    out.density = mesh.density;
    out.triangles.reserve(4 * mesh.triangles.size());
    std::unordered_map<std::uint64_t, int> midpoint;
    midpoint.reserve(3 * mesh.triangles.size() / 2);
    auto middle = [&](int a, int b) {
        auto [it, inserted] = midpoint.emplace(undirected_edge_key(a, b), static_cast<int>(out.positions.size()));
        if (inserted) {
            out.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
            out.density.push_back(0.5 * (mesh.density[a] + mesh.density[b]));
        }
        return it->second;
    };
    for (const Triangle& t : mesh.triangles) {
        const int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
        out.triangles.push_back({t[0], ab, ca});
        out.triangles.push_back({ab, t[1], bc});
        out.triangles.push_back({ca, bc, t[2]});
        out.triangles.push_back({ab, bc, ca});
    }
    return out;
}

}  // namespace

SurfaceMesh subdivided(const SurfaceMesh& mesh, int levels) {
    SurfaceMesh out = mesh;
    for (int level = 0; level < levels; ++level) out = split_once(out);
    order_spatially(out);
    return out;
}

}  // namespace ccbn
