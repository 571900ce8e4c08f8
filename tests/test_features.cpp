// Sharp features: detection and chaining on a cube, file errors, and the
// optimizer keeping points on the curves of a CAD part while the capacity
// tolerance holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>

#include "edit/feature_editor.h"
#include "features/feature_curves.h"
#include "features/feature_snapping.h"
#include "analysis/spacing_statistics.h"
#include "mesh/mesh_loader.h"
#include "optimize/capacity_optimizer.h"
#include "temp_dir.h"
#include "test_meshes.h"
#include "util/errors.h"

namespace ccbn {
namespace {

using test::cube;

TEST(FeatureCurves, CubeHasTwelveEdgeCurvesBetweenEightCorners) {
    SurfaceMesh m = cube(4);
    FeatureCurves f = detect_feature_curves(m, 60);
    EXPECT_EQ(f.corners.size(), 8u);
    ASSERT_EQ(f.curves.size(), 12u);
    for (const FeatureCurve& c : f.curves) {
        EXPECT_EQ(c.vertices.size(), 5u);  // 4 segments per cube edge
        EXPECT_FALSE(c.closed);
        const Vec3 d = m.positions[c.vertices.back()] - m.positions[c.vertices.front()];
        EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    }
    EXPECT_EQ(f.edges.size(), 48u);
    EXPECT_TRUE(detect_feature_curves(m, 95).empty());  // the cube's dihedral angles are 90 degrees
}

TEST(FeatureCurves, FilesAreCheckedAndChained) {
    SurfaceMesh m = cube(2);
    test::TempDir dir;
    FeatureCurves auto_curves = detect_feature_curves(m, 60);
    {
        std::ofstream out(dir.path("edges.txt"));
        out << "# two cube edges\n";
        for (const auto& e : auto_curves.edges) out << e[0] << ' ' << e[1] << '\n';
    }
    FeatureCurves read = read_feature_curves(m, dir.path("edges.txt"));
    EXPECT_EQ(read.curves.size(), auto_curves.curves.size());
    EXPECT_EQ(read.corners, auto_curves.corners);
    { std::ofstream(dir.path("bad.txt")) << "0 999\n"; }
    EXPECT_THROW(read_feature_curves(m, dir.path("bad.txt")), InputError);
    { std::ofstream(dir.path("not_edge.txt")) << auto_curves.corners[0] << ' ' << auto_curves.corners[0] << "\n"; }
    EXPECT_THROW(read_feature_curves(m, dir.path("not_edge.txt")), InputError);
    { std::ofstream(dir.path("junk.txt")) << "1 2 3\n"; }
    EXPECT_THROW(read_feature_curves(m, dir.path("junk.txt")), InputError);
    EXPECT_THROW(feature_curves_for(m, "auto:200"), InputError);
    EXPECT_THROW(feature_curves_for(m, dir.path("missing.txt")), InputError);
    EXPECT_TRUE(feature_curves_for(m, "none").empty());
}

double distance_to_curves(const SurfaceMesh& mesh, const FeatureCurves& f, const Vec3& p) {
    double best = INFINITY;
    for (const FeatureCurve& c : f.curves) best = std::min(best, (closest_on_curve(mesh, c, p) - p).norm());
    return best;
}

TEST(FeatureCurves, FandiskPointsLieOnTheCurvesWithoutGaps) {
    LoadedMesh loaded = load_mesh(CCBN_ASSETS_DIR "/fandisk.off");
    auto features = std::make_shared<const FeatureCurves>(detect_feature_curves(loaded.mesh));
    OptimizerSetup setup;
    setup.n = 1500;
    setup.features = features;
    CapacityOptimizer optimizer(loaded.mesh, setup);
    while (optimizer.step()) {
    }
    const OptimizerState& s = optimizer.state();
    ASSERT_TRUE(s.converged) << s.message;
    EXPECT_EQ(s.corner_points, static_cast<int>(features->corners.size()));
    int on_curves = 0;
    for (int i = 0; i < setup.n; ++i)
        if (optimizer.on_feature()[i]) {
            EXPECT_LT(distance_to_curves(loaded.mesh, *features, optimizer.points()[i]), 1e-9) << "point " << i;
            ++on_curves;
        }
    EXPECT_EQ(on_curves, s.feature_points);
    EXPECT_GT(on_curves, 200);
    for (int c : features->corners) {
        const Vec3& corner = loaded.mesh.positions[c];
        double nearest = INFINITY;
        for (const Vec3& p : optimizer.points()) nearest = std::min(nearest, (p - corner).norm());
        EXPECT_LT(nearest, 1e-12) << "corner " << c << " has no point";
    }
    const double spacing = hexagonal_spacing(surface_area(loaded.mesh), setup.n);
    EXPECT_LT(largest_feature_gap(loaded.mesh, *features, optimizer.points(), spacing), 2.0);
    RestrictedPowerDiagram check = compute_restricted_power_diagram(loaded.mesh, optimizer.points(), optimizer.weights());
    const double target = density_integral(loaded.mesh) / setup.n;
    for (double m : check.capacity) EXPECT_NEAR(m, target, setup.params.capacity_max_tolerance * target);
}

}  // namespace
}  // namespace ccbn

namespace ccbn {
namespace {

/// The gap along each curve by brute force: every point against every segment.
double brute_force_gap(const SurfaceMesh& mesh, const FeatureCurves& curves, const std::vector<Vec3>& points,
                       double spacing) {
    double largest = 0;
    for (const FeatureCurve& curve : curves.curves) {
        std::vector<double> at(curve.vertices.size(), 0.0), on;
        for (size_t k = 1; k < at.size(); ++k)
            at[k] = at[k - 1] + (mesh.positions[curve.vertices[k]] - mesh.positions[curve.vertices[k - 1]]).norm();
        for (const Vec3& p : points)
            for (size_t k = 0; k + 1 < curve.vertices.size(); ++k) {
                const Vec3 &a = mesh.positions[curve.vertices[k]], &b = mesh.positions[curve.vertices[k + 1]];
                const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
                if ((a + t * (b - a) - p).norm() <= 1e-9) {
                    on.push_back(at[k] + t * (b - a).norm());
                    break;
                }
            }
        std::sort(on.begin(), on.end());
        if (on.empty()) {
            largest = std::max(largest, at.back() / spacing);
            continue;
        }
        for (size_t k = 1; k < on.size(); ++k) largest = std::max(largest, (on[k] - on[k - 1]) / spacing);
        largest = std::max(largest, curve.closed ? (at.back() - on.back() + on.front()) / spacing
                                                 : std::max(on.front(), at.back() - on.back()) / spacing);
    }
    return largest;
}

TEST(FeatureCurves, TheGapSearchAgreesWithBruteForce) {
    const LoadedMesh fandisk = load_mesh(CCBN_ASSETS_DIR "/fandisk.off");
    const FeatureCurves curves = detect_feature_curves(fandisk.mesh);
    // Points on the curves (at random along random segments) and off them.
    std::vector<Vec3> points;
    unsigned state = 7;
    auto next = [&] { return (state = state * 1103515245u + 12345u) / 4294967296.0; };
    for (int k = 0; k < 400; ++k) {
        const auto& e = curves.edges[size_t(next() * curves.edges.size())];
        points.push_back(fandisk.mesh.positions[e[0]] + next() * (fandisk.mesh.positions[e[1]] - fandisk.mesh.positions[e[0]]));
        points.push_back(fandisk.mesh.positions[size_t(next() * fandisk.mesh.vertex_count())] + Vec3(1e-3, 0, 0));
    }
    const double spacing = 0.05;
    EXPECT_NEAR(largest_feature_gap(fandisk.mesh, curves, points, spacing), brute_force_gap(fandisk.mesh, curves, points, spacing),
                1e-9);
}

TEST(FeatureEditor, ToggledDetectedAndClearedEdgesUndoExactly) {
    auto mesh = std::make_shared<const SurfaceMesh>(cube(4));
    FeatureEditor editor(mesh, FeatureCurves{});
    EXPECT_EQ(editor.curves(), nullptr);
    const FeatureEdit detected = editor.detect(60);
    ASSERT_EQ(editor.edge_count(), 48u) << "12 cube edges of 4 mesh edges each";
    EXPECT_EQ(detected.added.size(), 48u);
    EXPECT_EQ(editor.curves()->curves.size(), 12u);
    EXPECT_EQ(editor.curves()->corners.size(), 8u);

    // A point just inside a triangle, next to one of its sides: that side is picked.
    const Triangle& t = mesh->triangles[5];
    const Vec3 a = mesh->positions[t[0]], b = mesh->positions[t[1]], c = mesh->positions[t[2]];
    const Vec3 near_ab = 0.49 * a + 0.49 * b + 0.02 * c;
    const FeatureEditor::Edge ab = {std::min(t[0], t[1]), std::max(t[0], t[1])};
    EXPECT_EQ(editor.nearest_edge(near_ab, 5), ab);
    const bool was = editor.has(ab);
    const FeatureEdit toggled = editor.toggle(ab);
    EXPECT_NE(editor.has(ab), was);
    editor.apply(toggled, true);
    EXPECT_EQ(editor.has(ab), was);
    EXPECT_EQ(editor.edge_count(), 48u);

    const FeatureEdit cleared = editor.clear();
    EXPECT_EQ(editor.edge_count(), 0u);
    EXPECT_EQ(editor.curves(), nullptr);
    editor.apply(cleared, true);
    EXPECT_EQ(editor.edge_count(), 48u);
    EXPECT_EQ(editor.curves()->corners.size(), 8u);
    EXPECT_TRUE(editor.set(ab, was).empty()) << "setting an edge to what it is changes nothing";
}

TEST(FeatureEditor, SavedEdgesLoadBackAndABadFileIsRefusedNamingIt) {
    test::TempDir dir;
    auto mesh = std::make_shared<const SurfaceMesh>(cube(3));
    FeatureEditor editor(mesh, detect_feature_curves(*mesh));
    const std::string path = dir.path("edges.txt");
    editor.save(path);
    FeatureEditor fresh(mesh, FeatureCurves{});
    const FeatureEdit loaded = fresh.load(path);
    EXPECT_EQ(fresh.edge_count(), editor.edge_count());
    EXPECT_EQ(loaded.added.size(), editor.edge_count());
    EXPECT_EQ(fresh.curves()->curves.size(), 12u);
    const std::string bad = dir.file("bad.txt", "0 1\n5 nine\n");
    try {
        fresh.load(bad);
        FAIL() << "a malformed feature file was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(bad, 0), 0u) << e.what();
    }
    EXPECT_EQ(fresh.edge_count(), editor.edge_count()) << "a refused file changes nothing";
}

}  // namespace
}  // namespace ccbn
