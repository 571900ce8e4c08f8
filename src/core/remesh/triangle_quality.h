#pragma once
// How well shaped a triangle mesh's triangles are, in the terms remeshing
// papers report: the smallest angle and the share of small angles, the
// aspect ratio (circumradius over twice the inradius: 1 for an equilateral
// triangle), and the valence of the vertices.
#include <map>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct TriangleQuality {
    double min_angle = 0;  ///< degrees
    double max_angle = 0;
    double mean_min_angle = 0;        ///< mean over triangles of their smallest angle
    double share_below_30 = 0;        ///< of all angles
    double share_below_10 = 0;
    double max_aspect_ratio = 0;
    double mean_aspect_ratio = 0;
    int degenerate_triangles = 0;     ///< zero area: no angles, infinite aspect
    std::map<int, int> valence;       ///< valence -> vertices (vertices with a triangle)
};

/// The triangle's smallest angle in degrees (0 for a degenerate one).
double smallest_angle(const Vec3& a, const Vec3& b, const Vec3& c);

/// Per vertex, how many vertices it shares an edge with (0: on no triangle).
std::vector<int> vertex_valences(int vertex_count, const std::vector<Triangle>& triangles);

TriangleQuality triangle_quality(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles);

}  // namespace ccbn
