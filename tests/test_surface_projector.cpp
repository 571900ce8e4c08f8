// Closest points on the surface against a brute-force search over every
// triangle, with and without a search hint.
#include <gtest/gtest.h>

#include <random>

#include "spatial/surface_projector.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

/// The closest point of triangle abc to p (Ericson, Real-Time Collision
/// Detection, 5.1.5), written out here as the reference.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denominator = 1 / (va + vb + vc);
    return a + ab * (vb * denominator) + ac * (vc * denominator);
}

double brute_force_distance(const SurfaceMesh& mesh, const Vec3& p) {
    double best = INFINITY;
    for (int t = 0; t < mesh.triangle_count(); ++t)
        best = std::min(best, (closest_on_triangle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)) - p).norm());
    return best;
}

TEST(SurfaceProjector, ClosestPointsAgreeWithBruteForceWithAnyHint) {
    const SurfaceMesh mesh = test::bumpy_grid(12);
    const SurfaceProjector projector(mesh);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coordinate(-0.3, 1.3);
    std::uniform_int_distribution<int> triangle(0, mesh.triangle_count() - 1);
    std::vector<Vec3> queries;
    std::vector<SurfacePoint> near_hints, far_hints;
    for (int k = 0; k < 400; ++k) {
        const Vec3 q(coordinate(rng), coordinate(rng), 0.5 * coordinate(rng) - 0.25);
        queries.push_back(q);
        near_hints.push_back(projector.closest(q + Vec3(0.02, -0.01, 0.03)));  // where it was before a small move
        const int t = triangle(rng);  // anywhere on the surface
        far_hints.push_back({(mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3, t});
    }
    const auto plain = projector.closest_all(queries), near = projector.closest_all(queries, near_hints),
               far = projector.closest_all(queries, far_hints);
    for (size_t k = 0; k < queries.size(); ++k) {
        const double expected = brute_force_distance(mesh, queries[k]);
        for (const auto* found : {&plain, &near, &far}) {
            const SurfacePoint& s = (*found)[k];
            EXPECT_NEAR((s.position - queries[k]).norm(), expected, 1e-12) << k;
            // The point lies in the triangle it names.
            const Vec3 in = closest_on_triangle(s.position, mesh.corner(s.triangle, 0), mesh.corner(s.triangle, 1),
                                                mesh.corner(s.triangle, 2));
            EXPECT_LT((in - s.position).norm(), 1e-12) << k;
        }
    }
}

}  // namespace
}  // namespace ccbn
