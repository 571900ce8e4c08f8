// The viewer's coarse preview mesh (scene/preview_mesh.h), checked against
// the exact surface it stands for: the unit sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "scene/preview_mesh.h"
#include "scene/remesh_scene.h"
#include "scene/scene_builder.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

double farthest_off_unit_sphere(const SurfaceMesh& mesh) {
    double worst = 0;
    for (const Vec3& p : mesh.positions) worst = std::max(worst, std::abs(p.norm() - 1));
    return worst;
}

/// How many triangles use each undirected edge.
std::map<std::pair<int, int>, int> edge_uses(const SurfaceMesh& mesh) {
    std::map<std::pair<int, int>, int> uses;
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
    return uses;
}

TEST(PreviewMesh, AMeshSmallEnoughIsCopiedAsItIs) {
    const SurfaceMesh sphere = test::icosphere(2);
    const SurfaceMesh preview = scene::preview_mesh(sphere, sphere.triangle_count());
    EXPECT_EQ(preview.positions, sphere.positions);
    EXPECT_EQ(preview.triangles, sphere.triangles);
}

TEST(PreviewMesh, ASurfaceWithoutExtentIsCopied) {
    // Every corner at one point: no grid to cluster on, and nothing to draw anyway.
    SurfaceMesh point;
    point.positions.assign(3, Vec3(1, 2, 3));
    point.triangles.assign(4, Triangle{0, 1, 2});
    const SurfaceMesh preview = scene::preview_mesh(point, 2);
    EXPECT_EQ(preview.positions, point.positions);
    EXPECT_EQ(preview.triangles, point.triangles);
}

TEST(PreviewMesh, ACoarseSphereKeepsToTheSphereWithoutHoles) {
    const SurfaceMesh sphere = test::icosphere(5);  // 20480 triangles
    const SurfaceMesh preview = scene::preview_mesh(sphere, 2000);
    EXPECT_LE(preview.triangle_count(), 2000);
    EXPECT_GE(preview.triangle_count(), 1000) << "far coarser than asked";
    // A triangle of the preview spans about 0.1: its chords dip 1.3e-3
    // inside the sphere, and its corners are as far outside.
    EXPECT_LT(farthest_off_unit_sphere(preview), 3e-3);
    EXPECT_NEAR(surface_area(preview), surface_area(sphere), 0.03 * surface_area(sphere));
    for (const auto& [edge, uses] : edge_uses(preview))
        ASSERT_EQ(uses, 2) << "edge " << edge.first << "-" << edge.second << " is not between two triangles";
}

TEST(PreviewMesh, ACubeKeepsItsCornersAndEdges) {
    // Each point is placed on the planes of its vertices' triangles: on a
    // face, an edge or a corner of the cube, not inside it as their mean would be.
    const SurfaceMesh cube = test::cube(16);
    const SurfaceMesh preview = scene::preview_mesh(cube, 400);
    EXPECT_LE(preview.triangle_count(), 400);
    Vec3 lo = preview.positions[0], hi = lo;
    for (const Vec3& p : preview.positions) {
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        const double off_faces = std::min(p.cwiseAbs().minCoeff(), (p - Vec3::Ones()).cwiseAbs().minCoeff());
        EXPECT_LT(off_faces, 1e-9) << p.transpose() << " is not on the cube's surface";
    }
    EXPECT_LT((lo - Vec3::Zero()).norm(), 1e-9);
    EXPECT_LT((hi - Vec3::Ones()).norm(), 1e-9);
}

TEST(PreviewMesh, EachSetOfCornersIsDrawnOnce) {
    // Every triangle twice, once each way round: the coarse copy must not
    // draw any of its triangles twice either.
    SurfaceMesh doubled = test::icosphere(4);
    const int n = doubled.triangle_count();
    for (int t = 0; t < n; ++t) {
        const Triangle& f = doubled.triangles[t];
        doubled.triangles.push_back({f[0], f[2], f[1]});
    }
    const SurfaceMesh preview = scene::preview_mesh(doubled, 1000);
    EXPECT_LE(preview.triangle_count(), 1000);
    EXPECT_GE(preview.triangle_count(), 250);
    std::map<Triangle, int> seen;
    for (Triangle t : preview.triangles) {
        std::sort(t.begin(), t.end());
        EXPECT_EQ(++seen[t], 1) << "corners " << t[0] << " " << t[1] << " " << t[2] << " drawn twice";
    }
}

TEST(PreviewMesh, TwoPiecesAreBothKept) {
    const SurfaceMesh pieces = test::two_components();
    const SurfaceMesh preview = scene::preview_mesh(pieces, pieces.triangle_count() / 2);
    EXPECT_LE(preview.triangle_count(), pieces.triangle_count() / 2);
    EXPECT_NEAR(surface_area(preview), surface_area(pieces), 0.1 * surface_area(pieces));
}

TEST(PreviewMesh, TheSceneShowsItWhileTheSurfaceStaysWhole) {
    const SurfaceMesh sphere = test::icosphere(4);
    const SurfaceMesh coarse = scene::preview_mesh(sphere, 500);
    scene::SceneData data;
    data.mesh = &sphere;
    const render::Scene plain = scene::build_scene(data, {});
    EXPECT_EQ(plain.preview.indices.size(), 3 * size_t(sphere.triangle_count()));
    data.preview_mesh = &coarse;
    const render::Scene previewed = scene::build_scene(data, {});
    EXPECT_EQ(previewed.preview.indices.size(), 3 * size_t(coarse.triangle_count()));
    EXPECT_EQ(previewed.preview.positions.size(), coarse.positions.size());
    EXPECT_EQ(previewed.surface.indices, plain.surface.indices);
    EXPECT_EQ(previewed.surface.positions, plain.surface.positions);
}

TEST(PreviewMesh, ARemeshShowsItWhileItsTrianglesStayWhole) {
    const SurfaceMesh sphere = test::icosphere(4);
    const SurfaceMesh coarse = scene::preview_mesh(sphere, 500);
    const auto angle = scene::RemeshColoring::MinAngle;
    const render::Scene plain = scene::build_remesh_scene(sphere.positions, sphere.triangles, angle);
    const render::Scene previewed = scene::build_remesh_scene(sphere.positions, sphere.triangles, angle, &coarse);
    EXPECT_EQ(plain.preview.indices.size(), 3 * size_t(sphere.triangle_count()));
    EXPECT_EQ(previewed.preview.indices.size(), 3 * size_t(coarse.triangle_count()));
    EXPECT_EQ(previewed.surface.positions, plain.surface.positions);
    EXPECT_EQ(previewed.surface.colors, plain.surface.colors);
}

}  // namespace
}  // namespace ccbn
