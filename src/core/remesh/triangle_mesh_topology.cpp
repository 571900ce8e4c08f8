#include "remesh/triangle_mesh_topology.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <tbb/parallel_sort.h>

#include "mesh/mesh_topology.h"
#include "util/disjoint_sets.h"

namespace ccbn {
namespace {

struct HalfEdge {
    std::uint64_t key;  ///< the undirected edge
    int from, to;
    int corner;  ///< 3 t + k: triangle t, starting at its corner k
    bool operator<(const HalfEdge& o) const { return key != o.key ? key < o.key : corner < o.corner; }
};

// Boundary half-edges chained end to start; a vertex where two loops touch
// may pair them either way, which does not change how many loops there are.
int count_boundary_loops(const std::vector<HalfEdge>& boundary, int vertex_count) {
    std::vector<std::vector<int>> leaving(vertex_count);
    for (int h = 0; h < static_cast<int>(boundary.size()); ++h) leaving[boundary[h].from].push_back(h);
    std::vector<char> used(boundary.size(), 0);
    int loops = 0;
    for (size_t start = 0; start < boundary.size(); ++start) {
        if (used[start]) continue;
        ++loops;
        for (int h = static_cast<int>(start); h >= 0;) {
            used[h] = 1;
            int next = -1;
            for (int g : leaving[boundary[h].to])
                if (!used[g]) next = g;
            h = next;
        }
    }
    return loops;
}

}  // namespace

SurfaceTopology surface_topology(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
    SurfaceTopology topo;
    int classes = 0;
    const std::vector<int> id = equal_position_classes(positions, classes);
    std::vector<Triangle> merged;
    merged.reserve(triangles.size());
    for (const Triangle& t : triangles) {
        const Triangle m{id[t[0]], id[t[1]], id[t[2]]};
        if (m[0] != m[1] && m[1] != m[2] && m[0] != m[2]) merged.push_back(m);
    }
    topo.triangles = static_cast<int>(merged.size());

    std::vector<char> used(classes, 0);
    std::vector<HalfEdge> halves;
    halves.reserve(3 * merged.size());
    DisjointSets component(classes);
    for (int t = 0; t < topo.triangles; ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = merged[t][k], b = merged[t][(k + 1) % 3];
            used[a] = 1;
            halves.push_back({undirected_edge_key(a, b), a, b, 3 * t + k});
            component.join(a, b);
        }
    for (int v = 0; v < classes; ++v) used[v] ? ++topo.vertices : ++topo.isolated_vertices;
    for (int v = 0; v < classes; ++v)
        if (used[v] && component.find(v) == v) ++topo.components;

    // Corners around a vertex are one fan when edges with two triangles join
    // them all; the corner of vertex `from` in half-edge h's triangle is h.corner.
    tbb::parallel_sort(halves.begin(), halves.end());
    DisjointSets fan(3 * topo.triangles);
    auto corner_of = [&](int c, int v) {
        const int t = c / 3;
        for (int k = 0; k < 3; ++k)
            if (merged[t][k] == v) return 3 * t + k;
        return c;
    };
    std::vector<HalfEdge> boundary;
    for (size_t k = 0; k < halves.size();) {
        size_t end = k;
        while (end < halves.size() && halves[end].key == halves[k].key) ++end;
        ++topo.edges;
        if (end - k == 1) {
            ++topo.boundary_edges;
            boundary.push_back(halves[k]);
        } else if (end - k > 2) {
            ++topo.non_manifold_edges;
        } else {
            const HalfEdge &h = halves[k], &g = halves[k + 1];
            if (h.from == g.from) ++topo.misoriented_edges;
            fan.join(corner_of(h.corner, h.from), corner_of(g.corner, h.from));
            fan.join(corner_of(h.corner, h.to), corner_of(g.corner, h.to));
        }
        k = end;
    }
    std::vector<int> fan_of(classes, -1);
    std::vector<char> counted(classes, 0);
    for (int c = 0; c < 3 * topo.triangles; ++c) {
        const int v = merged[c / 3][c % 3];
        const int root = fan.find(c);
        if (fan_of[v] < 0) fan_of[v] = root;
        else if (fan_of[v] != root && !counted[v]) counted[v] = 1, ++topo.non_manifold_vertices;
    }

    std::vector<Triangle> sorted = merged;
    for (Triangle& t : sorted) std::sort(t.begin(), t.end());
    std::sort(sorted.begin(), sorted.end());
    topo.duplicate_triangles = static_cast<int>(sorted.end() - std::unique(sorted.begin(), sorted.end()));

    topo.boundary_loops = count_boundary_loops(boundary, classes);
    topo.genus = (2 * topo.components - topo.euler_characteristic() - topo.boundary_loops) / 2;
    return topo;
}

}  // namespace ccbn
