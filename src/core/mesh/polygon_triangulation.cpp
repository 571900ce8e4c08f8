#include "mesh/polygon_triangulation.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ccbn {
namespace {

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {  // twice the signed area of abc
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

Vec3 newell_normal(const std::vector<Vec3>& positions, const int* corners, int count) {
    Vec3 normal = Vec3::Zero();
    const Vec3& origin = positions[corners[0]];
    for (int k = 1; k + 1 < count; ++k)
        normal += (positions[corners[k]] - origin).cross(positions[corners[k + 1]] - origin);
    return normal;
}

/// No other remaining corner lies in the closed triangle abc (corners at the
/// same place as a, b or c do not block: they are the same point).
bool is_empty(const std::vector<Vec2>& q, const std::vector<int>& ring, int a, int b, int c) {
    for (int k : ring) {
        if (k == a || k == b || k == c) continue;
        const Vec2& p = q[k];
        if (p == q[a] || p == q[b] || p == q[c]) continue;
        if (cross(q[a], q[b], p) >= 0 && cross(q[b], q[c], p) >= 0 && cross(q[c], q[a], p) >= 0) return false;
    }
    return true;
}

/// Two edges of the polygon that are not neighbours cross each other.
bool crosses_itself(const std::vector<Vec2>& q) {
    const int m = static_cast<int>(q.size());
    auto side = [](const Vec2& a, const Vec2& b, const Vec2& p) {
        const double c = cross(a, b, p);
        return (c > 0) - (c < 0);
    };
    for (int i = 0; i < m; ++i)
        for (int j = i + 2; j < m; ++j) {
            if (i == 0 && j == m - 1) continue;  // neighbours through the closing edge
            const Vec2 &a = q[i], &b = q[(i + 1) % m], &c = q[j], &d = q[(j + 1) % m];
            const int s1 = side(a, b, c), s2 = side(a, b, d), s3 = side(c, d, a), s4 = side(c, d, b);
            if (s1 * s2 < 0 && s3 * s4 < 0) return true;
        }
    return false;
}

}  // namespace

bool triangulate_polygon(const std::vector<Vec3>& positions, const int* corners, int count,
                         std::vector<Triangle>& out) {
    if (count == 3) {
        out.push_back({corners[0], corners[1], corners[2]});
        return true;
    }
    const Vec3 normal = newell_normal(positions, corners, count);
    std::vector<int> ring(count);
    for (int k = 0; k < count; ++k) ring[k] = k;
    auto fan = [&] {
        for (size_t k = 1; k + 1 < ring.size(); ++k)
            out.push_back({corners[ring[0]], corners[ring[k]], corners[ring[k + 1]]});
    };
    if (normal.squaredNorm() == 0) {  // collinear, or a figure eight
        for (int k = 2; k < count; ++k)
            if ((positions[corners[k - 1]] - positions[corners[0]])
                    .cross(positions[corners[k]] - positions[corners[0]])
                    .squaredNorm() > 0)
                return false;
        fan();
        return true;
    }
    // Plane coordinates in which the polygon runs counter-clockwise.
    const Vec3 n = normal.normalized();
    const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
    std::vector<Vec2> q(count);
    for (int k = 0; k < count; ++k) {
        const Vec3 d = positions[corners[k]] - positions[corners[0]];
        q[k] = Vec2(d.dot(u), d.dot(v));
    }
    if (crosses_itself(q)) return false;
    while (ring.size() > 3) {
        const int m = static_cast<int>(ring.size());
        bool clipped = false;
        for (int k = 0; k < m && !clipped; ++k) {
            const int a = ring[(k + m - 1) % m], b = ring[k], c = ring[(k + 1) % m];
            if (cross(q[a], q[b], q[c]) <= 0 || !is_empty(q, ring, a, b, c)) continue;
            out.push_back({corners[a], corners[b], corners[c]});
            ring.erase(ring.begin() + k);
            clipped = true;
        }
        if (clipped) continue;
        // No ear: what is left has no area (collinear corners), or crosses itself.
        double area = 0;
        for (int k = 1; k + 1 < m; ++k) area += cross(q[ring[0]], q[ring[k]], q[ring[k + 1]]);
        double extent = 0;
        for (int k : ring) extent = std::max(extent, q[k].squaredNorm());
        if (std::abs(area) > 1e-12 * extent) return false;
        fan();
        return true;
    }
    out.push_back({corners[ring[0]], corners[ring[1]], corners[ring[2]]});
    return true;
}

}  // namespace ccbn
