#pragma once
// A convex polygon inside one mesh triangle, clipped by power bisectors.
// Each vertex carries the interpolated density; each edge (from vertex k to
// k+1) remembers what made it: a triangle side, or the bisector with a site.
// Storage grows but never shrinks, so the inner clipping loop does not allocate.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

/// Edge labels: >= 0 is the neighbouring site across a bisector, kTriangleSide
/// an edge on the mesh triangle's own boundary.
constexpr int kTriangleSide = -1;

struct ClipPolygon {
    std::vector<Vec3> points;
    std::vector<double> density;
    std::vector<int> edge_label;  ///< label of the edge points[k] -> points[k+1]
    int count = 0;

    int size() const { return count; }
    bool empty() const { return count < 3; }
    void reserve(int n) {
        if (static_cast<int>(points.size()) >= n) return;
        points.resize(2 * n);
        density.resize(2 * n);
        edge_label.resize(2 * n);
    }
    void set(int k, const Vec3& p, double rho, int label) {
        points[k] = p;
        density[k] = rho;
        edge_label[k] = label;
    }
    /// Triangle t with corners from `positions` (the mesh's, or in the diagram's frame).
    void assign_triangle(const SurfaceMesh& mesh, const std::vector<Vec3>& positions, int t);
};

/// Keeps the part of `in` where site s is at least as power-close as site j:
///   pow(x, s) - pow(x, j) = 2 (x - x_s).(x_j - x_s) - |x_j - x_s|^2 - w_s + w_j <= 0.
/// Writes into `out`; the new edge gets label j.
/// Returns false when every vertex already satisfies it (`out` untouched).
bool clip_by_bisector(const ClipPolygon& in, const Vec3& xs, double ws, const Vec3& xj, double wj, int j,
                      ClipPolygon& out);

}  // namespace ccbn
