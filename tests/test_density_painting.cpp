// The density brush against values computed here from its definition, on
// meshes whose reached vertices are known; and the edit history's undo and
// redo, which must give back the earlier densities bit for bit; and the
// editor's strokes and density files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "density/density_painter.h"
#include "edit/density_editor.h"
#include "edit/edit_history.h"
#include "temp_dir.h"
#include "util/errors.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

/// The falloff a vertex at distance d gets (0 outside the radius).
double falloff(const DensityBrush& brush, double d) {
    if (d >= brush.radius) return 0;
    const double s = 1 - (d / brush.radius) * (d / brush.radius);
    return brush.strength * s * s;
}

/// The triangle of the grid whose first corner is vertex (i, j), lower half.
int grid_face(int cells, int i, int j) { return 2 * (j * cells + i); }

TEST(DensityPainter, RaiseScalesEveryVertexWithinTheRadiusByItsFalloffAndNoOther) {
    const SurfaceMesh grid = test::bumpy_grid(40);
    DensityPainter painter(grid);
    std::vector<double> density(grid.vertex_count(), 2.0);
    const std::vector<double> original = density;
    const DensityBrush brush{BrushMode::Raise, 0.15, 0.8};
    const int face = grid_face(40, 20, 20);
    const Vec3 centre = (grid.corner(face, 0) + grid.corner(face, 1) + grid.corner(face, 2)) / 3.0;
    const std::vector<int> changed = painter.paint(brush, centre, face, original, density);

    int inside = 0;
    for (int v = 0; v < grid.vertex_count(); ++v) {
        const double f = falloff(brush, (grid.positions[v] - centre).norm());
        if (f > 0) ++inside;
        if (f > 0) {
            EXPECT_NEAR(density[v], 2.0 * (1 + f), 1e-14) << v;
        } else {
            EXPECT_EQ(density[v], 2.0) << v;
        }
    }
    EXPECT_GT(inside, 50);
    EXPECT_EQ(static_cast<int>(changed.size()), inside);
}

TEST(DensityPainter, ASheetCloseByButNotJoinedWithinTheRadiusKeepsItsDensity) {
    // Two flat sheets 1e-3 apart, as the two sides of a thin plate.
    SurfaceMesh plate = test::bumpy_grid(20);
    for (Vec3& p : plate.positions) p.z() = 0;
    const int half = plate.vertex_count();
    const size_t faces = plate.triangles.size();
    for (int v = 0; v < half; ++v) plate.positions.push_back(plate.positions[v] + Vec3(0, 0, 1e-3));
    for (size_t t = 0; t < faces; ++t) {
        const Triangle& tri = plate.triangles[t];
        plate.triangles.push_back({tri[0] + half, tri[2] + half, tri[1] + half});
    }
    plate.density.assign(plate.positions.size(), 1.0);
    DensityPainter painter(plate);
    std::vector<double> density = plate.density;
    const int face = grid_face(20, 10, 10);
    const Vec3 centre = plate.corner(face, 0);
    painter.paint({BrushMode::Raise, 0.2, 1.0}, centre, face, plate.density, density);
    for (int v = 0; v < half; ++v)
        if ((plate.positions[v] - centre).norm() < 0.19) {
            EXPECT_GT(density[v], 1.0) << v;
        }
    for (int v = half; v < plate.vertex_count(); ++v) EXPECT_EQ(density[v], 1.0) << "the other sheet, vertex " << v;
}

TEST(DensityPainter, LowerUndoesRaiseAndEraseReturnsToTheOriginal) {
    const SurfaceMesh grid = test::bumpy_grid(30);
    DensityPainter painter(grid);
    const std::vector<double> original(grid.vertex_count(), 1.0);
    std::vector<double> density = original;
    const int face = grid_face(30, 12, 17);
    const Vec3 centre = grid.corner(face, 1);
    painter.paint({BrushMode::Raise, 0.2, 0.6}, centre, face, original, density);
    std::vector<double> raised = density;
    painter.paint({BrushMode::Lower, 0.2, 0.6}, centre, face, original, density);
    for (int v = 0; v < grid.vertex_count(); ++v) EXPECT_NEAR(density[v], 1.0, 1e-15) << v;

    density = raised;
    const std::vector<int> changed = painter.paint({BrushMode::Erase, 0.2, 1.0}, centre, face, original, density);
    // Strength 1 at distance 0: the centre vertex is back exactly; the rest
    // moved towards 1 by their falloff.
    const int centre_vertex = grid.triangles[face][1];
    EXPECT_EQ(density[centre_vertex], 1.0);
    for (int v : changed) {
        const double f = falloff({BrushMode::Erase, 0.2, 1.0}, (grid.positions[v] - centre).norm());
        EXPECT_NEAR(density[v], raised[v] + f * (1.0 - raised[v]), 1e-14) << v;
    }
}

TEST(DensityPainter, SmoothPullsEachReachedVertexTowardsItsOneRingMean) {
    const SurfaceMesh grid = test::bumpy_grid(20);
    DensityPainter painter(grid);
    std::mt19937 engine(3);
    std::uniform_real_distribution<double> noise(0.5, 1.5);
    std::vector<double> density(grid.vertex_count());
    for (double& rho : density) rho = noise(engine);
    const std::vector<double> before = density;
    const int face = grid_face(20, 10, 10);
    const Vec3 centre = grid.corner(face, 0);
    const DensityBrush brush{BrushMode::Smooth, 0.25, 0.7};
    const std::vector<int> changed = painter.paint(brush, centre, face, before, density);
    ASSERT_FALSE(changed.empty());
    // The one-ring, brute force: the vertices sharing a triangle with v.
    for (int v : changed) {
        std::vector<int> ring;
        for (const Triangle& t : grid.triangles)
            for (int k = 0; k < 3; ++k)
                if (t[k] == v)
                    for (int m = 0; m < 3; ++m)
                        if (m != k && std::find(ring.begin(), ring.end(), t[m]) == ring.end()) ring.push_back(t[m]);
        double mean = 0;
        for (int u : ring) mean += before[u];
        mean /= ring.size();
        const double f = falloff(brush, (grid.positions[v] - centre).norm());
        EXPECT_NEAR(density[v], before[v] + f * (mean - before[v]), 1e-14) << v;
        EXPECT_GT(density[v], 0);
    }
}

/// Undoes the history's last edit on `density` (a density edit); false if none.
bool undo_density(EditHistory& history, std::vector<double>& density) {
    const Edit* edit = history.undo();
    if (!edit) return false;
    std::get<DensityEdit>(*edit).apply(density, true);
    return true;
}

bool redo_density(EditHistory& history, std::vector<double>& density) {
    const Edit* edit = history.redo();
    if (!edit) return false;
    std::get<DensityEdit>(*edit).apply(density, false);
    return true;
}

TEST(EditHistory, UndoAndRedoGiveBackEachDensityBitForBit) {
    std::vector<double> density = {1.0, 2.0, 3.0, 4.0};
    const std::vector<double> first = density;
    EditHistory history;
    std::vector<double> second = {1.0, 2.5, 3.0, 4.0 / 3.0};
    history.record(DensityEdit::between(density, second));
    density = second;
    std::vector<double> third = {0.1, 2.5, 3.0, 4.0 / 3.0};
    history.record(DensityEdit::between(density, third));
    density = third;

    ASSERT_TRUE(undo_density(history, density));
    EXPECT_EQ(density, second);
    ASSERT_TRUE(undo_density(history, density));
    EXPECT_EQ(density, first);
    EXPECT_FALSE(undo_density(history, density));
    ASSERT_TRUE(redo_density(history, density));
    EXPECT_EQ(density, second);

    // A new edit after an undo drops what could have been redone.
    std::vector<double> other = {1.0, 2.5, 7.0, 4.0 / 3.0};
    history.record(DensityEdit::between(density, other));
    density = other;
    EXPECT_FALSE(history.can_redo());
    ASSERT_TRUE(undo_density(history, density));
    EXPECT_EQ(density, second);
}

TEST(EditHistory, PastItsLimitTheOldestEditIsForgotten) {
    EditHistory history(3);
    std::vector<double> density = {0.0};
    for (int k = 1; k <= 5; ++k) {
        history.record(DensityEdit::between(density, {double(k)}));
        density = {double(k)};
    }
    EXPECT_EQ(history.size(), 3u);
    while (undo_density(history, density)) {
    }
    EXPECT_EQ(density, std::vector<double>{2.0}) << "edits 3, 4 and 5 undone; 1 and 2 forgotten";
    history.record(DensityEdit::between(density, density));
    EXPECT_TRUE(history.can_redo()) << "an empty edit is not recorded";
}

TEST(EditHistory, PinsAndDensityStrokesUndoInTheOrderTheyWereMade) {
    EditHistory history;
    std::vector<double> density = {1.0, 1.0};
    std::vector<char> pins;
    history.record(DensityEdit::between(density, {1.0, 3.0}));
    density = {1.0, 3.0};
    history.record(PinEdit::between(pins, {0, 0, 1}));
    pins = {0, 0, 1};
    const Edit* last = history.undo();
    ASSERT_TRUE(last && std::holds_alternative<PinEdit>(*last));
    std::get<PinEdit>(*last).apply(pins, true);
    EXPECT_EQ(pins, (std::vector<char>{0, 0, 0}));
    ASSERT_TRUE(undo_density(history, density));
    EXPECT_EQ(density, (std::vector<double>{1.0, 1.0}));
    // A reset brings new points: its pin edits go, the density's stay.
    ASSERT_TRUE(history.redo() && history.redo());
    history.forget<PinEdit>();
    EXPECT_EQ(history.size(), 1u);
    EXPECT_TRUE(std::holds_alternative<DensityEdit>(*history.undo()));
}

TEST(DensityEditor, AStrokeIsOneEditAndUndoRestoresTheDensityBitForBit) {
    auto grid = std::make_shared<const SurfaceMesh>(test::bumpy_grid(30));
    DensityEditor editor(grid);
    editor.brush = {BrushMode::Raise, 0.1, 0.5};
    const std::vector<double> start = editor.density();
    editor.begin_stroke();
    for (double x = 0.3; x <= 0.7; x += 0.05) EXPECT_TRUE(editor.dab(Vec3(x, 0.5, 0.3)));  // above the surface
    const DensityEdit stroke = editor.end_stroke();
    const std::vector<double> painted = editor.density();
    EXPECT_NE(painted, start);
    EXPECT_EQ(editor.painted_mesh()->density, painted);
    EXPECT_EQ(DensityEdit::between(start, painted).vertices, stroke.vertices) << "the stroke is the whole change";
    // The dabs landed on the surface under the points: the middle of the
    // stroke is raised, a far corner is not.
    EXPECT_GT(painted[15 * 31 + 15], 1.0);
    EXPECT_EQ(painted[0], 1.0);
    const auto version = editor.version();
    editor.apply(stroke, true);
    EXPECT_EQ(editor.density(), start);
    EXPECT_GT(editor.version(), version);
    editor.apply(stroke, false);
    EXPECT_EQ(editor.density(), painted);
    EXPECT_FALSE(editor.dab(Vec3(0.5, 0.5, 0))) << "no dab outside a stroke";
}

TEST(DensityEditor, ASavedDensityLoadsBackExactlyAndAnotherMeshsIsRefused) {
    test::TempDir dir;
    auto grid = std::make_shared<const SurfaceMesh>(test::bumpy_grid(20));
    DensityEditor editor(grid);
    editor.brush = {BrushMode::Raise, 0.3, 0.9};
    editor.begin_stroke();
    editor.dab(Vec3(0.5, 0.5, 0));
    editor.end_stroke();
    const std::vector<double> painted = editor.density();
    const std::string path = dir.path("painted.ply");
    editor.save(path);

    DensityEditor fresh(grid);
    const DensityEdit loaded = fresh.load(path);
    EXPECT_EQ(fresh.density(), painted);
    fresh.apply(loaded, true);  // loading is an edit
    EXPECT_EQ(fresh.density(), grid->density);

    auto other = std::make_shared<const SurfaceMesh>(test::bumpy_grid(21));
    DensityEditor elsewhere(other);
    try {
        elsewhere.load(path);
        FAIL() << "a density painted on another mesh was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
    }
    EXPECT_EQ(elsewhere.density(), other->density);
}

}  // namespace
}  // namespace ccbn
