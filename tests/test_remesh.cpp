// Remeshing: the measures against hand-counted meshes and closed forms, the
// dual against a brute-force convex hull, the repairs on broken triangle
// sets, and whole remeshes of a sphere, a torus, a disc and a cube with its
// features keeping their topology, orientation, edges and corners.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "features/feature_curves.h"
#include "mesh/mesh_topology.h"
#include "remesh/hausdorff_distance.h"
#include "remesh/remesh_repair.h"
#include "remesh/restricted_triangulation.h"
#include "remesh/surface_remeshing.h"
#include "remesh/triangle_mesh_topology.h"
#include "remesh/triangle_quality.h"
#include "spatial/surface_projector.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

using test::cube;
using test::icosphere;

SurfaceTopology topology_of(const SurfaceMesh& m) { return surface_topology(m.positions, m.triangles); }

TEST(SurfaceTopology, CountsAClosedSphereATorusAnOpenGridAndTwoPieces) {
    const SurfaceTopology sphere = topology_of(icosphere(2));
    EXPECT_EQ(sphere.vertices, 162);
    EXPECT_EQ(sphere.edges, 480);
    EXPECT_EQ(sphere.triangles, 320);
    EXPECT_EQ(sphere.euler_characteristic(), 2);
    EXPECT_EQ(sphere.genus, 0);
    EXPECT_TRUE(sphere.watertight());
    EXPECT_TRUE(sphere.oriented());

    const SurfaceTopology torus = topology_of(test::torus(1, 0.4, 24, 12));
    EXPECT_EQ(torus.euler_characteristic(), 0);
    EXPECT_EQ(torus.genus, 1);
    EXPECT_TRUE(torus.watertight());

    const SurfaceTopology grid = topology_of(test::bumpy_grid(4));
    EXPECT_EQ(grid.boundary_loops, 1);
    EXPECT_EQ(grid.boundary_edges, 16);
    EXPECT_EQ(grid.genus, 0);
    EXPECT_TRUE(grid.manifold());

    EXPECT_EQ(topology_of(test::two_components()).components, 2);
}

TEST(SurfaceTopology, FindsANonManifoldEdgeABowtieAFlippedTriangleAndADuplicate) {
    SurfaceMesh fin = icosphere(1);
    fin.positions.push_back(Vec3(2, 2, 2));
    const Triangle first = fin.triangles[0];
    fin.triangles.push_back({first[0], first[1], fin.vertex_count() - 1});
    EXPECT_EQ(topology_of(fin).non_manifold_edges, 1);

    SurfaceMesh bowtie;
    bowtie.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0), Vec3(-1, -1, 0)};
    bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
    EXPECT_EQ(topology_of(bowtie).non_manifold_vertices, 1);
    EXPECT_FALSE(topology_of(bowtie).manifold());

    SurfaceMesh flipped = icosphere(1);
    std::swap(flipped.triangles[5][1], flipped.triangles[5][2]);
    EXPECT_EQ(topology_of(flipped).misoriented_edges, 3);

    SurfaceMesh doubled = icosphere(1);
    doubled.triangles.push_back(doubled.triangles[3]);
    EXPECT_EQ(topology_of(doubled).duplicate_triangles, 1);
}

TEST(TriangleQuality, AnglesAndAspectRatiosOfKnownTriangles) {
    const double pi = 3.14159265358979323846;
    std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, std::sqrt(3.0) / 2, 0)};
    TriangleQuality q = triangle_quality(p, {{0, 1, 2}});
    EXPECT_NEAR(q.min_angle, 60, 1e-12);
    EXPECT_NEAR(q.max_angle, 60, 1e-12);
    EXPECT_NEAR(q.max_aspect_ratio, 1, 1e-12);

    p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};  // right isosceles: R = sqrt(2)/2, r = (2 - sqrt(2))/2
    q = triangle_quality(p, {{0, 1, 2}});
    EXPECT_NEAR(q.min_angle, 45, 1e-12);
    EXPECT_NEAR(q.max_angle, 90, 1e-12);
    EXPECT_NEAR(q.max_aspect_ratio, (std::sqrt(2.0) / 2) / (2 - std::sqrt(2.0)), 1e-12);

    p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, std::tan(20 * pi / 180), 0)};  // 90, 70, 20 degrees
    q = triangle_quality(p, {{0, 1, 2}});
    EXPECT_NEAR(q.min_angle, 20, 1e-12);
    EXPECT_NEAR(q.share_below_30, 1.0 / 3, 1e-15);
    EXPECT_EQ(q.share_below_10, 0);

    const SurfaceMesh ico = test::icosahedron();
    q = triangle_quality(ico.positions, ico.triangles);
    ASSERT_EQ(q.valence.size(), 1u);
    EXPECT_EQ(q.valence.at(5), 12);
}

TEST(HausdorffDistance, OfParallelAndOfNestedSquares) {
    const SurfaceMesh unit = test::rectangle(1, 1);
    SurfaceMesh lifted = unit;
    for (Vec3& p : lifted.positions) p.z() += 0.1;
    HausdorffDistance d = hausdorff_distance(unit.positions, unit.triangles, lifted.positions, lifted.triangles, 1e-6);
    EXPECT_NEAR(d.a_to_b, 0.1, 1e-6);
    EXPECT_NEAR(d.b_to_a, 0.1, 1e-6);

    const SurfaceMesh wide = test::rectangle(2, 1);  // holds the unit square
    d = hausdorff_distance(unit.positions, unit.triangles, wide.positions, wide.triangles, 1e-6);
    EXPECT_NEAR(d.a_to_b, 0, 1e-6);
    EXPECT_NEAR(d.b_to_a, 1, 1e-6);
}

// On a surface star-shaped around the centre of the unit sphere, the
// restricted Voronoi diagram of points on that sphere is the central
// projection of their spherical one: |lambda u - s|^2 = lambda^2 + 1 -
// 2 lambda u.s orders the sites by u.s whatever lambda. So the dual is the
// points' convex hull, found here by brute force (all others below a face).
TEST(RestrictedTriangulation, OfPointsOnASphereIsTheirConvexHull) {
    const SurfaceMesh mesh = icosphere(4);
    std::mt19937 engine(5);
    std::normal_distribution<double> gauss;
    std::vector<Vec3> points(120);
    for (Vec3& p : points) p = Vec3(gauss(engine), gauss(engine), gauss(engine)).normalized();
    std::set<std::array<int, 3>> hull;
    const int n = static_cast<int>(points.size());
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            for (int k = j + 1; k < n; ++k) {
                Vec3 normal = (points[j] - points[i]).cross(points[k] - points[i]);
                if (normal.dot(points[i]) < 0) normal = -normal;
                bool face = true;
                for (int l = 0; l < n && face; ++l)
                    face = l == i || l == j || l == k || (points[l] - points[i]).dot(normal) < 0;
                if (face) hull.insert({i, j, k});
            }
    ASSERT_EQ(static_cast<int>(hull.size()), 2 * n - 4);

    const RestrictedTriangulation rrt = restricted_triangulation(mesh, points, std::vector<double>(n, 0.0));
    std::set<std::array<int, 3>> dual;
    for (const DualTriangle& t : rrt.triangles) {
        std::array<int, 3> sorted = t.corners;
        std::sort(sorted.begin(), sorted.end());
        dual.insert(sorted);
        EXPECT_TRUE(t.agreed);
        // Counter-clockwise seen from outside, like the mesh.
        const Vec3 normal = (points[t.corners[1]] - points[t.corners[0]]).cross(points[t.corners[2]] - points[t.corners[0]]);
        EXPECT_GT(normal.dot(points[t.corners[0]]), 0);
    }
    EXPECT_EQ(dual, hull);
    EXPECT_EQ(rrt.cells_in_pieces, 0);
}

TEST(RemeshRepair, LeavesOutAThirdTriangleOnAnEdgeClosesAHoleAndPlacesALostVertex) {
    const SurfaceMesh sphere = icosphere(2);
    std::vector<DualTriangle> dual;
    for (const Triangle& t : sphere.triangles)
        if (std::find(t.begin(), t.end(), 0) == t.end()) dual.push_back({t, 3, true});  // vertex 0's fan is missing
    const int removed = sphere.triangle_count() - static_cast<int>(dual.size());
    ASSERT_EQ(removed, 5);
    const Triangle t0 = dual[0].corners;
    dual.push_back({{t0[0], t0[1], 0}, 2, false});  // a third triangle on edge t0[0]-t0[1]: the least trusted
    RemeshRepairs repairs;
    const std::vector<Triangle> repaired =
        repaired_triangulation(sphere.positions, dual, {}, {}, repairs);
    EXPECT_EQ(repairs.left_out, 1);
    EXPECT_EQ(repairs.holes_closed, 1);
    EXPECT_EQ(repairs.hole_triangles, 3);  // a pentagon
    EXPECT_EQ(repairs.vertices_inserted, 1);
    const SurfaceTopology topology = surface_topology(sphere.positions, repaired);
    EXPECT_TRUE(topology.watertight());
    EXPECT_TRUE(topology.oriented());
    EXPECT_EQ(topology.genus, 0);
    EXPECT_EQ(topology.isolated_vertices, 0);
    EXPECT_EQ(static_cast<int>(repaired.size()), sphere.triangle_count());
    EXPECT_EQ(static_cast<int>(repairs.log.size()), repairs.total());
}

SampleRequest request_for(int n, std::shared_ptr<const FeatureCurves> features = nullptr) {
    SampleRequest request;
    request.n = n;
    request.seed = 3;
    request.features = std::move(features);
    return request;
}

/// Every triangle turns the way the input's triangle nearest its centre does.
void expect_oriented_like(const SurfaceMesh& input, const Remesh& remesh) {
    const SurfaceProjector projector(input);
    for (const Triangle& t : remesh.triangles) {
        const Vec3 c = (remesh.positions[t[0]] + remesh.positions[t[1]] + remesh.positions[t[2]]) / 3;
        const int nearest = projector.closest(c).triangle;
        const Vec3 normal = (remesh.positions[t[1]] - remesh.positions[t[0]]).cross(remesh.positions[t[2]] - remesh.positions[t[0]]);
        ASSERT_GT(normal.dot(triangle_normal(input, nearest)), 0);
    }
}

TEST(SurfaceRemeshing, ASphereGivesAClosedGenusZeroMeshTurningOutward) {
    const SurfaceMesh mesh = icosphere(3);
    const RemeshRun run = remesh_surface(mesh, request_for(400));
    const SurfaceTopology& out = run.remesh.measures.output;
    EXPECT_EQ(out.vertices - out.edges + out.triangles, 2);
    EXPECT_TRUE(out.watertight());
    EXPECT_TRUE(run.remesh.measures.topology_kept());
    EXPECT_EQ(out.vertices, 400);
    EXPECT_LT(run.remesh.measures.max_cell_deviation, 1e-6);
    EXPECT_LT(run.remesh.measures.hausdorff.two_sided(), 0.05);
    expect_oriented_like(mesh, run.remesh);
}

TEST(SurfaceRemeshing, ATorusGivesAClosedGenusOneMesh) {
    const SurfaceMesh mesh = test::torus(1, 0.35, 64, 24);
    const RemeshRun run = remesh_surface(mesh, request_for(600));
    const SurfaceTopology& out = run.remesh.measures.output;
    EXPECT_TRUE(out.watertight());
    EXPECT_EQ(out.genus, 1);
    EXPECT_EQ(out.euler_characteristic(), 0);
    EXPECT_TRUE(run.remesh.measures.topology_kept());
    expect_oriented_like(mesh, run.remesh);
}

TEST(SurfaceRemeshing, ADiscKeepsItsBoundaryLoopOnTheBoundaryPoints) {
    const SurfaceMesh mesh = test::bumpy_grid(12);
    const RemeshRun run = remesh_surface(mesh, request_for(300));
    const RemeshMeasures& m = run.remesh.measures;
    EXPECT_EQ(m.output.boundary_loops, 1);
    EXPECT_TRUE(m.output.manifold());
    EXPECT_EQ(m.output.genus, 0);
    EXPECT_TRUE(m.topology_kept());
    // The boundary is sampled as a curve, and its points follow each other on remesh edges.
    EXPECT_GT(m.feature_segments, 20);
    EXPECT_EQ(m.feature_segments_kept, m.feature_segments);
    EXPECT_EQ(m.corners_kept, m.corners);  // the grid's four corners
    EXPECT_EQ(m.corners, 4);
    expect_oriented_like(mesh, run.remesh);
}

TEST(SurfaceRemeshing, ACubeWithFeaturesKeepsItsTwelveEdgesAndEightCorners) {
    const SurfaceMesh mesh = cube(8);
    auto features = std::make_shared<const FeatureCurves>(detect_feature_curves(mesh));
    ASSERT_EQ(features->curves.size(), 12u);
    const RemeshRun run = remesh_surface(mesh, request_for(600, features));
    const RemeshMeasures& m = run.remesh.measures;
    EXPECT_TRUE(m.topology_kept());
    EXPECT_EQ(m.corners, 8);
    EXPECT_EQ(m.corners_kept, 8);
    EXPECT_GT(m.feature_segments, 12 * 3);
    EXPECT_EQ(m.feature_segments_kept, m.feature_segments);
    // The corners are remesh vertices exactly: the cube's own corners.
    std::set<std::array<double, 3>> corner_positions;
    for (const Vec3& p : run.remesh.positions)
        if ((p.x() == 0 || p.x() == 1) && (p.y() == 0 || p.y() == 1) && (p.z() == 0 || p.z() == 1))
            corner_positions.insert({p.x(), p.y(), p.z()});
    EXPECT_EQ(corner_positions.size(), 8u);
    expect_oriented_like(mesh, run.remesh);
}

}  // namespace
}  // namespace ccbn
