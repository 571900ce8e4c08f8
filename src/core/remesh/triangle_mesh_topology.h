#pragma once
// What a triangle mesh is as a surface: manifold or not, consistently
// oriented or not, its components, boundary loops and genus. Vertices with
// equal positions count as one, so an input whose reader split its vertices
// and a remesh of it are measured alike.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct SurfaceTopology {
    int vertices = 0;  ///< used by a triangle (after merging equal positions)
    int isolated_vertices = 0;
    int triangles = 0;
    int edges = 0;
    int boundary_edges = 0;
    int boundary_loops = 0;
    int components = 0;
    int non_manifold_edges = 0;     ///< more than two triangles
    int non_manifold_vertices = 0;  ///< their triangles form more than one fan
    int misoriented_edges = 0;      ///< two triangles running the same way along them
    int duplicate_triangles = 0;    ///< on the same three vertices as another
    int genus = 0;                  ///< sum over components of (2 - chi - boundary loops) / 2

    bool manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0 && duplicate_triangles == 0; }
    bool oriented() const { return misoriented_edges == 0; }
    bool watertight() const { return manifold() && boundary_edges == 0; }
    int euler_characteristic() const { return vertices - edges + triangles; }
};

SurfaceTopology surface_topology(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles);

}  // namespace ccbn
