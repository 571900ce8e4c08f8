#pragma once
// A convex polygon inside one mesh triangle, clipped by power bisectors.
// Each vertex carries the interpolated density; each edge (from vertex k to
// k+1) remembers what made it: a triangle side, or the bisector with a site.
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

    int size() const { return static_cast<int>(points.size()); }
    bool empty() const { return points.size() < 3; }
    void clear() {
        points.clear();
        density.clear();
        edge_label.clear();
    }
    void push(const Vec3& p, double rho, int label) {
        points.push_back(p);
        density.push_back(rho);
        edge_label.push_back(label);
    }
    void assign_triangle(const SurfaceMesh& mesh, int t);
};

/// Keeps the part of `in` where site s is at least as power-close as site j:
///   pow(x, s) - pow(x, j) = 2 (x - x_s).(x_j - x_s) - |x_j - x_s|^2 - w_s + w_j <= 0.
/// Writes into `out` (cleared first); the new edge gets label j.
/// Returns false when every vertex already satisfies it (`out` untouched).
bool clip_by_bisector(const ClipPolygon& in, const Vec3& xs, double ws, const Vec3& xj, double wj, int j,
                      ClipPolygon& out);

}  // namespace ccbn
