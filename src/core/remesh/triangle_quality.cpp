#include "remesh/triangle_quality.h"

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>
#include <set>

namespace ccbn {
namespace {

constexpr double kDegrees = 180 / M_PI;

// The angle at a between b and c, robust for small angles (atan2 of the
// cross and dot products, not acos of a cosine near 1).
double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 u = b - a, v = c - a;
    return std::atan2(u.cross(v).norm(), u.dot(v)) * kDegrees;
}

// R / (2 r) = a b c / (8 (s - a)(s - b)(s - c)) with s the half perimeter
// (R = a b c / 4A, r = A / s and Heron), without the square root.
double aspect_ratio(double a, double b, double c) {
    const double s = 0.5 * (a + b + c);
    const double denominator = 8 * (s - a) * (s - b) * (s - c);
    return denominator > 0 ? a * b * c / denominator : INFINITY;
}

}  // namespace

double smallest_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
    return std::min({corner_angle(a, b, c), corner_angle(b, c, a), corner_angle(c, a, b)});
}

std::vector<int> vertex_valences(int vertex_count, const std::vector<Triangle>& triangles) {
    std::vector<std::set<int>> ring(vertex_count);
    for (const Triangle& t : triangles)
        for (int k = 0; k < 3; ++k) ring[t[k]].insert(t[(k + 1) % 3]), ring[t[(k + 1) % 3]].insert(t[k]);
    std::vector<int> valence(vertex_count);
    for (int v = 0; v < vertex_count; ++v) valence[v] = static_cast<int>(ring[v].size());
    return valence;
}

TriangleQuality triangle_quality(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
    TriangleQuality q;
    q.min_angle = 180;
    long angles = 0, below_30 = 0, below_10 = 0;
    double sum_min = 0, sum_aspect = 0;
    int measured = 0;
    for (const Triangle& t : triangles) {
        const Vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
        if ((b - a).cross(c - a).norm() <= 0) {
            ++q.degenerate_triangles;
            continue;
        }
        const double corner[3] = {corner_angle(a, b, c), corner_angle(b, c, a), corner_angle(c, a, b)};
        for (double angle : corner) {
            ++angles;
            below_30 += angle < 30;
            below_10 += angle < 10;
        }
        const double smallest = *std::min_element(corner, corner + 3);
        q.min_angle = std::min(q.min_angle, smallest);
        q.max_angle = std::max(q.max_angle, *std::max_element(corner, corner + 3));
        sum_min += smallest;
        const double aspect = aspect_ratio((b - c).norm(), (c - a).norm(), (a - b).norm());
        q.max_aspect_ratio = std::max(q.max_aspect_ratio, aspect);
        sum_aspect += aspect;
        ++measured;
    }
    if (measured == 0) q.min_angle = 0;
    else q.mean_min_angle = sum_min / measured, q.mean_aspect_ratio = sum_aspect / measured;
    if (angles > 0) q.share_below_30 = double(below_30) / angles, q.share_below_10 = double(below_10) / angles;
    if (q.degenerate_triangles > 0) q.max_aspect_ratio = INFINITY;

    for (int valence : vertex_valences(static_cast<int>(positions.size()), triangles))
        if (valence > 0) ++q.valence[valence];
    return q;
}

}  // namespace ccbn
