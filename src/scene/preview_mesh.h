#pragma once
// A coarse copy of a mesh for the frames in which the camera moves. A
// software renderer (llvmpipe under Xvfb) spends its time per triangle, not
// per pixel: the 75K-triangle bunny alone takes 20-50 ms a frame, so a
// million-face mesh cannot be turned at 30 frames a second as it is.
#include "mesh/surface_mesh.h"

namespace ccbn::scene {

/// The preview's size: about 15 ms a frame of llvmpipe on 2 cores at 1280x720.
constexpr int kPreviewTriangles = 20000;

/// The mesh with at most `max_triangles` triangles, by vertex clustering
/// (Rossignac and Borrel): the vertices in one cell of a grid become one,
/// placed where the squared distances to their triangles' planes are least
/// (Lindstrom 2000), and the triangles left with three distinct corners stay,
/// each set of corners once. Linear in the mesh's size, so a million faces
/// take a fraction of a second (OpenMesh's decimater took 4 s for 75K, 21 s
/// for 300K). It is a picture, not a mesh to compute on: thin parts may
/// flatten and its topology may change. A mesh small enough is copied.
/// Positions and triangles only.
SurfaceMesh preview_mesh(const SurfaceMesh& mesh, int max_triangles = kPreviewTriangles);

}  // namespace ccbn::scene
