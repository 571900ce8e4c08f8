#pragma once
// Counts of what a mesh file holds that users should know about but that
// ccbn handles: degenerate faces, boundaries, non-manifold edges, components.
#include <algorithm>
#include <cstdint>
#include <string>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct MeshTopology {
    int vertices = 0;
    int triangles = 0;
    int distinct_positions = 0;  ///< vertices after merging equal coordinates
    int degenerate_triangles = 0;
    int boundary_edges = 0;
    int non_manifold_edges = 0;  ///< edges with more than two triangles
    int duplicate_triangles = 0; ///< triangles on the same three positions as an earlier one
    int components = 0;          ///< connected through shared positions
};

/// For each point, the number of its class of exactly equal positions
/// (+0.0 and -0.0 equal), classes numbered in order of first occurrence.
std::vector<int> equal_position_classes(const std::vector<Vec3>& points, int& classes);

/// One 64-bit key per undirected edge a-b (the smaller index in the high half).
inline std::uint64_t undirected_edge_key(int a, int b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
}

/// Computes the counts on vertices merged by exact position, so that a reader
/// that split non-manifold vertices does not hide them.
MeshTopology analyze_topology(const SurfaceMesh& mesh);

/// One line for a console: "926 vertices, 1848 triangles, 0 boundary edges, ...".
std::string describe(const MeshTopology& topology);

}  // namespace ccbn
