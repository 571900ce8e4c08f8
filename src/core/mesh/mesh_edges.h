#pragma once
// The edges of a mesh by vertex index (no position merging, unlike
// mesh_topology.h), with the triangles that hold each: what the feature
// curves and the boundary tests of the densities both walk.
#include <map>
#include <utility>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

using MeshEdge = std::pair<int, int>;  ///< (lower, higher) vertex index

inline MeshEdge mesh_edge(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

/// Every edge and the triangles that hold it (two on a closed manifold).
std::map<MeshEdge, std::vector<int>> edge_triangles(const SurfaceMesh& mesh);

}  // namespace ccbn
