#include "mesh/mesh_topology.h"

#include <algorithm>
#include <map>
#include <set>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace ccbn {
namespace {

struct PositionHash {
    size_t operator()(const Vec3& p) const {
        std::hash<double> h;
        return h(p.x()) ^ (h(p.y()) * 31) ^ (h(p.z()) * 1000003);
    }
};
struct PositionEqual {
    bool operator()(const Vec3& a, const Vec3& b) const { return a == b; }
};

std::vector<int> merge_equal_positions(const SurfaceMesh& mesh, int& distinct) {
    std::unordered_map<Vec3, int, PositionHash, PositionEqual> first;
    std::vector<int> id(mesh.positions.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        id[v] = first.emplace(mesh.positions[v], static_cast<int>(first.size())).first->second;
    distinct = static_cast<int>(first.size());
    return id;
}

int find_root(std::vector<int>& parent, int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

}  // namespace

MeshTopology analyze_topology(const SurfaceMesh& mesh) {
    MeshTopology topo;
    topo.vertices = mesh.vertex_count();
    topo.triangles = mesh.triangle_count();
    std::vector<int> id = merge_equal_positions(mesh, topo.distinct_positions);

    std::map<std::pair<int, int>, int> edge_faces;
    std::vector<int> parent(topo.distinct_positions);
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<char> used(topo.distinct_positions, 0);
    std::set<std::array<int, 3>> seen;
    for (int t = 0; t < mesh.triangle_count(); ++t) {
        if (triangle_area(mesh, t) <= 0) ++topo.degenerate_triangles;
        std::array<int, 3> corners = {id[mesh.triangles[t][0]], id[mesh.triangles[t][1]], id[mesh.triangles[t][2]]};
        std::sort(corners.begin(), corners.end());
        if (!seen.insert(corners).second) ++topo.duplicate_triangles;
        for (int k = 0; k < 3; ++k) {
            int a = id[mesh.triangles[t][k]], b = id[mesh.triangles[t][(k + 1) % 3]];
            used[a] = 1;
            if (a == b) continue;
            ++edge_faces[{std::min(a, b), std::max(a, b)}];
            parent[find_root(parent, a)] = find_root(parent, b);
        }
    }
    for (const auto& [edge, faces] : edge_faces) {
        if (faces == 1) ++topo.boundary_edges;
        if (faces > 2) ++topo.non_manifold_edges;
    }
    for (int v = 0; v < topo.distinct_positions; ++v)
        if (used[v] && find_root(parent, v) == v) ++topo.components;
    return topo;
}

std::string describe(const MeshTopology& t) {
    std::ostringstream out;
    out << t.vertices << " vertices, " << t.triangles << " triangles, " << t.components << " component"
        << (t.components == 1 ? "" : "s") << ", " << t.boundary_edges << " boundary edges, "
        << t.non_manifold_edges << " non-manifold edges, " << t.degenerate_triangles << " degenerate triangles";
    if (t.duplicate_triangles > 0) out << ", " << t.duplicate_triangles << " duplicate triangles (counted twice)";
    return out.str();
}

}  // namespace ccbn
