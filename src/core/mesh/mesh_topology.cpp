#include "mesh/mesh_topology.h"
#include "util/disjoint_sets.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <tbb/parallel_sort.h>

namespace ccbn {
namespace {


}  // namespace

std::vector<int> equal_position_classes(const std::vector<Vec3>& points, int& classes) {
    const int n = static_cast<int>(points.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    auto less = [&](int a, int b) {
        const Vec3 &p = points[a], &q = points[b];
        if (p.x() != q.x()) return p.x() < q.x();
        if (p.y() != q.y()) return p.y() < q.y();
        if (p.z() != q.z()) return p.z() < q.z();
        return a < b;
    };
    tbb::parallel_sort(order.begin(), order.end(), less);
    // Each run of equal positions is represented by its first (smallest) index.
    std::vector<int> representative(n);
    for (int k = 0; k < n;) {
        int end = k;
        while (end < n && points[order[end]] == points[order[k]]) representative[order[end++]] = order[k];
        k = end;
    }
    std::vector<int> id(n);
    classes = 0;
    for (int v = 0; v < n; ++v) id[v] = representative[v] == v ? classes++ : id[representative[v]];
    return id;
}

MeshTopology analyze_topology(const SurfaceMesh& mesh) {
    MeshTopology topo;
    topo.vertices = mesh.vertex_count();
    topo.triangles = mesh.triangle_count();
    const std::vector<int> id = equal_position_classes(mesh.positions, topo.distinct_positions);

    // Edges and triangles as sorted index tuples, counted by sorting: a
    // million-face mesh takes a fraction of a second (a std::map took seconds).
    std::vector<std::uint64_t> edges;
    std::vector<std::array<int, 3>> corners;
    edges.reserve(3 * static_cast<size_t>(mesh.triangle_count()));
    corners.reserve(mesh.triangle_count());
    DisjointSets component(topo.distinct_positions);
    std::vector<char> used(topo.distinct_positions, 0);
    for (int t = 0; t < mesh.triangle_count(); ++t) {
        if (triangle_area(mesh, t) <= 0) ++topo.degenerate_triangles;
        std::array<int, 3> c = {id[mesh.triangles[t][0]], id[mesh.triangles[t][1]], id[mesh.triangles[t][2]]};
        for (int k = 0; k < 3; ++k) {
            const int a = c[k], b = c[(k + 1) % 3];
            used[a] = 1;
            if (a == b) continue;
            edges.push_back(undirected_edge_key(a, b));
            component.join(a, b);
        }
        std::sort(c.begin(), c.end());
        corners.push_back(c);
    }
    tbb::parallel_sort(edges.begin(), edges.end());
    for (size_t k = 0; k < edges.size();) {
        size_t end = k;
        while (end < edges.size() && edges[end] == edges[k]) ++end;
        if (end - k == 1) ++topo.boundary_edges;
        if (end - k > 2) ++topo.non_manifold_edges;
        k = end;
    }
    tbb::parallel_sort(corners.begin(), corners.end());
    for (size_t k = 1; k < corners.size(); ++k)
        if (corners[k] == corners[k - 1]) ++topo.duplicate_triangles;
    for (int v = 0; v < topo.distinct_positions; ++v)
        if (used[v] && component.find(v) == v) ++topo.components;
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
