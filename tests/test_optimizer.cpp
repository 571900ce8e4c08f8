// The capacity-constrained optimizer: convergence on several kinds of
// surfaces (checked by an independent diagram of the result), monotone F in
// vertex phases, determinism, and cells kept non-empty by the damped Newton.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>

#include "analysis/capacity_statistics.h"
#include "mesh/mesh_loader.h"
#include "optimize/capacity_optimizer.h"
#include "sampling/point_classes.h"
#include "spatial/surface_projector.h"
#include "test_meshes.h"
#include "util/errors.h"

namespace ccbn {
namespace {

/// Runs to the end and checks the capacities of the returned points and
/// weights with a fresh diagram, not with the optimizer's own numbers.
OptimizerState expect_converges(const SurfaceMesh& mesh, OptimizerSetup setup) {
    CapacityOptimizer optimizer(mesh, setup);
    int steps = 0;
    while (optimizer.step() && ++steps < 500) {
    }
    EXPECT_LT(steps, 500) << "does not terminate";
    const OptimizerState& s = optimizer.state();
    EXPECT_EQ(s.phase, Phase::Done) << s.message;
    EXPECT_TRUE(s.converged) << s.message;
    RestrictedPowerDiagram check = compute_restricted_power_diagram(mesh, optimizer.points(), optimizer.weights());
    const double mean = density_integral(mesh) / setup.n;
    double squares = 0;
    for (int i = 0; i < setup.n; ++i) squares += std::pow(check.capacity[i] - optimizer.targets()[i], 2);
    EXPECT_LE(std::sqrt(squares / setup.n) / mean, setup.params.capacity_tolerance);
    for (int i = 0; i < setup.n; ++i) EXPECT_NEAR(check.capacity[i], optimizer.targets()[i], 1e-4 * mean) << i;
    return s;
}

OptimizerSetup setup_for(int n, std::uint64_t seed = 1) {
    OptimizerSetup setup;
    setup.n = n;
    setup.seed = seed;
    return setup;
}

TEST(CapacityOptimizer, ConvergesOnASphere) { expect_converges(test::icosphere(3), setup_for(300)); }

TEST(CapacityOptimizer, ConvergesOnAGenusTwoSurface) {
    LoadedMesh eight = load_mesh(CCBN_ASSETS_DIR "/eight.off");
    ASSERT_EQ(analyze_topology(eight.mesh).boundary_edges, 0);
    expect_converges(eight.mesh, setup_for(400));
}

TEST(CapacityOptimizer, ConvergesOnAnOpenSurfaceWithDensity) {
    SurfaceMesh grid = test::bumpy_grid(12);
    test::randomize_density(grid, 5);
    expect_converges(grid, setup_for(250));
}

TEST(CapacityOptimizer, ConvergesOnTwoComponents) {
    // The components' masses are no whole multiple of the cell size: some
    // cell must span the gap, which the Newton system alone cannot create.
    OptimizerState s = expect_converges(test::two_components(), setup_for(60, 3));
    EXPECT_GT(s.bridges, 0);
}

TEST(CapacityOptimizer, EveryPointReachesItsClassTarget) {
    // Two classes, capacities 1:2, a quarter of the points in the large class.
    OptimizerSetup setup = setup_for(240, 6);
    setup.point_class = assign_classes(240, {3, 1});
    ASSERT_EQ(std::count(setup.point_class.begin(), setup.point_class.end(), 1), 60);
    for (int c : setup.point_class) setup.target_ratio.push_back(c == 0 ? 1.0 : 2.0);
    SurfaceMesh sphere = test::icosphere(3);
    expect_converges(sphere, setup);
    // 180 small + 60 large cells of twice the size share the area.
    const double small = density_integral(sphere) / (180 + 2 * 60);
    CapacityOptimizer optimizer(sphere, setup);
    while (optimizer.step()) {
    }
    for (int i = 0; i < 240; ++i)
        EXPECT_NEAR(optimizer.diagram().capacity[i], (setup.point_class[i] + 1) * small, 1e-5 * small);
}

TEST(CapacityOptimizer, PinnedPointsStayPutWhileTheirCellsReachTheirCapacities) {
    // Every seventh point pinned where it starts; the whole Algorithm 1 with
    // the randomness step, then a fresh diagram checks the capacities.
    const SurfaceMesh sphere = test::icosphere(3);
    OptimizerSetup setup = setup_for(300, 4);
    setup.pinned.assign(300, 0);
    for (int i = 0; i < 300; i += 7) setup.pinned[i] = 1;
    CapacityOptimizer start(sphere, setup);
    const std::vector<Vec3> initial = start.points();
    const OptimizerState s = expect_converges(sphere, setup);
    EXPECT_GT(s.vertex_iterations, 0);
    CapacityOptimizer optimizer(sphere, setup);
    while (optimizer.step()) {
    }
    int free_moved = 0, free_count = 0;
    for (int i = 0; i < 300; ++i) {
        if (setup.pinned[i]) {
            EXPECT_EQ(optimizer.points()[i], initial[i]) << "pinned point " << i << " moved";
        } else {
            ++free_count;
            free_moved += (optimizer.points()[i] - initial[i]).norm() > 1e-3;
        }
    }
    EXPECT_GT(free_moved, 0.9 * free_count) << "the free points still move";
}

TEST(CapacityOptimizer, PinsAreOneFlagPerPoint) {
    OptimizerSetup setup = setup_for(50);
    setup.pinned.assign(49, 1);
    EXPECT_THROW(CapacityOptimizer(test::icosphere(2), setup), InputError);
    setup.pinned.clear();
    CapacityOptimizer optimizer(test::icosphere(2), setup);
    EXPECT_THROW(optimizer.set_pinned(std::vector<char>(51, 1)), InputError);
    optimizer.set_pinned(std::vector<char>(50, 1));
    optimizer.manual_vertex_step();
    const std::vector<Vec3> before = optimizer.points();
    optimizer.manual_vertex_step();
    EXPECT_EQ(optimizer.points(), before) << "every point pinned: a vertex step moves none";
}

// A saved run reopened with its points, weights and progress goes on in the
// phase it had reached: stepped to the end, it gives the very points the
// run that was never interrupted gives. (Without the progress, it would
// begin a weight phase, and end elsewhere.)
TEST(CapacityOptimizer, AResumedRunGoesOnInThePhaseItHadReached) {
    const SurfaceMesh sphere = test::icosphere(3);
    OptimizerSetup setup = setup_for(200);
    setup.params.noise_sigma = 0;
    CapacityOptimizer whole(sphere, setup);
    while (!(whole.state().phase == Phase::Vertices && whole.state().phase_iteration == 1) && whole.step()) {
    }
    ASSERT_EQ(whole.state().phase, Phase::Vertices);
    OptimizerSetup reopened = setup;
    reopened.initial_points = whole.points();
    reopened.initial_weights = whole.weights();
    reopened.resume = run_progress(whole.state());
    CapacityOptimizer resumed(sphere, reopened);
    EXPECT_EQ(resumed.state().phase, Phase::Vertices);
    EXPECT_EQ(resumed.state().outer_iteration, whole.state().outer_iteration);
    while (whole.step()) {
    }
    while (resumed.step()) {
    }
    ASSERT_TRUE(whole.state().converged) << whole.state().message;
    EXPECT_TRUE(resumed.state().converged) << resumed.state().message;
    EXPECT_EQ(resumed.points(), whole.points());
    EXPECT_EQ(resumed.weights(), whole.weights());

    // A finished run reopens finished, with the same points.
    reopened.initial_points = whole.points();
    reopened.initial_weights = whole.weights();
    reopened.resume = run_progress(whole.state());
    CapacityOptimizer done(sphere, reopened);
    EXPECT_EQ(done.state().phase, Phase::Done);
    EXPECT_TRUE(done.state().converged);
    EXPECT_FALSE(done.step());
    EXPECT_EQ(done.points(), whole.points());
    // ... unless its tolerance was tightened since: then the final phase goes on.
    reopened.params.capacity_tolerance = 1e-3 * whole.state().capacity_rel_std;
    CapacityOptimizer tighter(sphere, reopened);
    EXPECT_EQ(tighter.state().phase, Phase::FinalWeights);
}

TEST(PointClasses, ExactCountsAndClearErrors) {
    std::vector<int> classes = assign_classes(10, {1, 1, 1});
    ASSERT_EQ(classes.size(), 10u);
    EXPECT_EQ(std::count(classes.begin(), classes.end(), 0), 4);  // the largest remainder goes first
    EXPECT_EQ(std::count(classes.begin(), classes.end(), 2), 3);
    EXPECT_EQ(parse_ratio_list("1:2.5", "--classes"), (std::vector<double>{1, 2.5}));
    EXPECT_THROW(parse_ratio_list("1:-2", "--classes"), InputError);
    EXPECT_THROW(parse_ratio_list("1::2", "--classes"), InputError);
    EXPECT_THROW(parse_ratio_list("a", "--classes"), InputError);
}

TEST(CapacityOptimizer, ArmijoRuleAndLbfgsAndCgAlsoConverge) {
    OptimizerSetup setup = setup_for(300, 2);
    setup.params.step_rule = StepRule::Armijo;
    setup.params.vertex_step = VertexStep::Lbfgs;
    setup.params.solver = LinearSolver::ConjugateGradient;
    expect_converges(test::icosphere(3), setup);
}

/// F(X) with the weights fixed must not increase over a vertex iteration.
void expect_f_decreases_in_vertex_phases(VertexStep step) {
    OptimizerSetup setup = setup_for(400, 4);
    setup.params.vertex_step = step;
    setup.params.max_vertex_drift = 10;  // let the phases run their course
    CapacityOptimizer optimizer(test::icosphere(3), setup);
    int checked = 0;
    while (!optimizer.finished()) {
        const Phase before = optimizer.state().phase;
        const double f_before = optimizer.state().functional;
        const int vertex_before = optimizer.state().vertex_iterations;
        optimizer.step();
        if (before == Phase::Vertices && optimizer.state().vertex_iterations > vertex_before) {
            EXPECT_LE(optimizer.state().functional, f_before + 1e-12 * std::abs(f_before));
            ++checked;
        }
    }
    EXPECT_GT(checked, 2);
}

TEST(CapacityOptimizer, FunctionalDecreasesInLloydVertexPhases) { expect_f_decreases_in_vertex_phases(VertexStep::Lloyd); }
TEST(CapacityOptimizer, FunctionalDecreasesInLbfgsVertexPhases) { expect_f_decreases_in_vertex_phases(VertexStep::Lbfgs); }

TEST(CapacityOptimizer, RandomnessImprovementBreaksHexagonsAndKeepsTheCapacities) {
    // Section 4.4: the converged points are mostly valence 6; the noise and
    // the short re-optimization lower that share while every capacity still
    // reaches its target (checked by expect_converges with a fresh diagram).
    SurfaceMesh sphere = test::icosphere(4);
    OptimizerSetup setup = setup_for(1500, 2);
    setup.params.max_vertex_iterations = 40;  // let the first loop settle into hexagons
    setup.params.max_vertex_drift = 1;
    OptimizerState s = expect_converges(sphere, setup);
    ASSERT_EQ(s.randomize_rounds, 1);
    EXPECT_GT(s.noise_perturbed_points, 300);
    CapacityOptimizer optimizer(sphere, setup);
    while (optimizer.step()) {
    }
    auto share6 = [](const std::vector<int>& valence) {
        return std::count(valence.begin(), valence.end(), 6) / double(valence.size());
    };
    const double before = share6(optimizer.state().valence_before_noise), after = share6(optimizer.diagram().valence);
    EXPECT_GT(before, 0.55);
    EXPECT_LT(after, before - 0.1) << "valence-6 share " << before << " -> " << after;

    setup.params.noise_sigma = 0;  // off: no perturbation round at all
    OptimizerState quiet = expect_converges(sphere, setup);
    EXPECT_EQ(quiet.randomize_rounds, 0);
}

TEST(CapacityOptimizer, SameSeedSamePoints) {
    SurfaceMesh mesh = test::icosphere(3);
    auto run = [&](std::uint64_t seed) {
        CapacityOptimizer optimizer(mesh, setup_for(200, seed));
        while (optimizer.step()) {
        }
        return optimizer.points();
    };
    std::vector<Vec3> a = run(7), b = run(7), c = run(8);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
    EXPECT_NE(a[0], c[0]);
}

TEST(CapacityOptimizer, DampedNewtonKeepsEveryCellNonEmptyFromVeryUnequalCells) {
    // 90% of the points crowd into a small cap: cells differ by orders of
    // magnitude, and a full Newton step would empty some of them.
    SurfaceMesh sphere = test::icosphere(4);
    OptimizerSetup setup = setup_for(200);
    std::mt19937 engine(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 200; ++i) {
        Vec3 p = i < 180 ? Vec3(0.15 * u(engine), 0.15 * u(engine), 1) : Vec3(u(engine), u(engine), u(engine));
        setup.initial_points.push_back(p.normalized());
    }
    setup.params.init_lloyd_iterations = 0;
    setup.params.max_vertex_iterations = 0;  // vertex steps may hide cells; only the weight steps are tested
    setup.params.noise_vertex_iterations = 0;
    setup.params.max_outer_iterations = 1;
    CapacityOptimizer optimizer(sphere, setup);
    ASSERT_EQ(optimizer.state().empty_cells, 0);
    double first = optimizer.state().capacity_max_rel_err;
    EXPECT_GT(first, 5.0);
    while (optimizer.step()) ASSERT_EQ(optimizer.state().empty_cells, 0) << "step " << optimizer.state().step << " " << to_string(optimizer.state().phase);
    EXPECT_TRUE(optimizer.state().converged) << optimizer.state().message;
}

TEST(CapacityOptimizer, StepsReportStateAndTakeNewParameters) {
    CapacityOptimizer optimizer(test::icosphere(3), setup_for(150));
    EXPECT_EQ(optimizer.state().phase, Phase::Initializing);
    optimizer.step();
    EXPECT_EQ(optimizer.state().init_iterations, 1);
    OptimizerParams p = optimizer.params();
    p.capacity_tolerance = 1e-9;
    optimizer.set_params(p);
    while (optimizer.step()) {
    }
    EXPECT_LE(optimizer.state().capacity_rel_std, 1e-9);
    EXPECT_EQ(optimizer.state().history.size(), size_t(optimizer.state().step + 1));
    optimizer.reset(5);
    EXPECT_EQ(optimizer.state().step, 0);
    EXPECT_EQ(optimizer.state().phase, Phase::Initializing);
}

TEST(CapacityOptimizer, AnAbandonedRunStopsAtItsNextDiagram) {
    std::atomic<bool> abandon{false};
    OptimizerSetup setup = setup_for(150);
    setup.abandon = &abandon;
    CapacityOptimizer optimizer(test::icosphere(3), setup);
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(optimizer.step());  // unset, it changes nothing
    const int diagrams = optimizer.state().rpd_evaluations;
    EXPECT_GT(diagrams, 0);
    abandon = true;
    EXPECT_THROW(optimizer.step(), RunAbandoned);
    EXPECT_EQ(optimizer.state().rpd_evaluations, diagrams) << "a diagram was computed after the run was abandoned";
}

TEST(CapacityOptimizer, BadArgumentsAreRefused) {
    SurfaceMesh mesh = test::icosphere(2);
    EXPECT_THROW(CapacityOptimizer(mesh, setup_for(0)), InputError);
    EXPECT_THROW(CapacityOptimizer(mesh, setup_for(1 << 24)), InputError);
    OptimizerSetup bad = setup_for(50);
    bad.params.alpha1 = -1;
    EXPECT_THROW(CapacityOptimizer(mesh, bad), InputError);
    bad = setup_for(50);
    bad.params.capacity_tolerance = NAN;
    EXPECT_THROW(CapacityOptimizer(mesh, bad), InputError);
}

SurfaceMesh moved(SurfaceMesh mesh, const Vec3& offset) {
    for (Vec3& p : mesh.positions) p += offset;
    return mesh;
}

TEST(PointCountText, IsRefusedWithItsReasonHoweverManyDigits) {
    EXPECT_EQ(point_count_text_problem("10"), "");
    EXPECT_EQ(point_count_text_problem("+50"), "");
    EXPECT_EQ(point_count_text_problem(std::to_string(kMaxPointCount)), "");
    const std::string too_many = " points are more than ccbn takes (at most 20000000)";
    EXPECT_EQ(point_count_text_problem(std::to_string(kMaxPointCount + 1)), std::to_string(kMaxPointCount + 1) + too_many);
    EXPECT_EQ(point_count_text_problem("100000000000"), "100000000000" + too_many);  // past int, fits 64 bits
    EXPECT_EQ(point_count_text_problem("99999999999999999999999"), "99999999999999999999999" + too_many);
    for (const char* low : {"0", "-0", "-5", "-10000000000", "-99999999999999999999"})
        EXPECT_EQ(point_count_text_problem(low), "the number of points must be at least 1") << low;
    for (const char* odd : {"", "+", "-", "1e4", "10.0", "abc", " 10", "10 ", "0x10"})
        EXPECT_EQ(point_count_text_problem(odd), "'" + std::string(odd) + "' is not a whole number") << odd;
}

TEST(CapacityOptimizer, ConvergesFarFromTheOrigin) {
    // 1e9 from the origin, double steps are 2.4e-7 (at 2e9): a surveyed scan's
    // coordinates. The capacities are checked by a fresh diagram.
    expect_converges(moved(test::icosphere(3), Vec3(1e9, -2e9, 5e8)), setup_for(300));
}

TEST(CapacityOptimizer, PointsCloserThanTheCoordinatesCanTellApartAreRefused) {
    // At 1e15, doubles step by 0.125, and 300 points on the unit sphere lie
    // 0.2 apart: refused before any work, with the reason.
    const SurfaceMesh far = moved(test::icosphere(3), Vec3(1e15, 0, 0));
    try {
        CapacityOptimizer optimizer(far, setup_for(300));
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nearer the origin"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(validate_point_count(far, 20));  // 0.8 apart: steps of 0.16 spacings
}

}  // namespace
}  // namespace ccbn

namespace ccbn {
namespace {

int run_to_end(CapacityOptimizer& optimizer) {
    int steps = 0;
    while (optimizer.step() && ++steps < 1000) {
    }
    return steps;
}

TEST(CapacityOptimizerRecovery, AnUnreachableToleranceEndsWithTheBestStateNotAFailure) {
    OptimizerSetup setup = setup_for(200, 3);
    setup.params.capacity_tolerance = 1e-16;  // below what sums of double areas can hold
    setup.params.noise_sigma = 0;
    CapacityOptimizer optimizer(test::icosphere(3), setup);
    EXPECT_LT(run_to_end(optimizer), 1000);
    const OptimizerState& s = optimizer.state();
    EXPECT_EQ(s.phase, Phase::Done);
    EXPECT_FALSE(s.converged);
    EXPECT_NE(s.message.find("double precision"), std::string::npos) << s.message;
    // The state handed out is the best the run saw, and a fresh diagram agrees.
    double best = INFINITY;
    for (const HistoryRow& row : s.history) best = std::min(best, row.capacity_rel_std);
    const RestrictedPowerDiagram check = compute_restricted_power_diagram(optimizer.mesh(), optimizer.points(), optimizer.weights());
    const double measured = capacity_statistics(check.capacity, optimizer.targets()).relative_std;
    EXPECT_LT(measured, 1e-12);
    EXPECT_LE(s.capacity_rel_std, best * (1 + 1e-9));
}

TEST(CapacityOptimizerRecovery, StopKeepsTheBestStateAndSaysWhy) {
    CapacityOptimizer optimizer(test::icosphere(3), setup_for(300, 2));
    double best = INFINITY;
    while (optimizer.state().phase != Phase::Vertices || optimizer.state().phase_iteration < 2) {
        ASSERT_TRUE(optimizer.step());
        if (optimizer.state().empty_cells == 0) best = std::min(best, optimizer.state().capacity_rel_std);
    }
    ASSERT_GT(optimizer.state().capacity_rel_std, 2 * best);  // mid vertex phase: the capacities drifted
    optimizer.stop("interrupted by the test");
    const OptimizerState& s = optimizer.state();
    EXPECT_EQ(s.phase, Phase::Done);
    EXPECT_NE(s.message.find("interrupted by the test"), std::string::npos);
    EXPECT_NEAR(s.capacity_rel_std, best, 1e-12);
    const RestrictedPowerDiagram check = compute_restricted_power_diagram(optimizer.mesh(), optimizer.points(), optimizer.weights());
    EXPECT_NEAR(capacity_statistics(check.capacity, optimizer.targets()).relative_std, best, 1e-12);
    EXPECT_FALSE(optimizer.step());
}

// A weight phase that cannot step (here: no step may be halved, and the
// vertex phase may drift far, so the next weight phase starts where no full
// step is accepted) goes back to the best state, the end of the previous
// weight phase, and converges from there in the final phase.
TEST(CapacityOptimizerRecovery, AWeightPhaseThatCannotStepRecoversFromTheBestState) {
    OptimizerSetup setup = setup_for(300, 1);
    setup.params.noise_sigma = 0;
    setup.params.max_vertex_drift = 1;
    SurfaceMesh sphere = test::icosphere(3);
    test::randomize_density(sphere, 5);
    CapacityOptimizer optimizer(sphere, setup);
    while (optimizer.state().phase != Phase::Vertices) ASSERT_TRUE(optimizer.step());
    OptimizerParams strict = optimizer.params();
    strict.max_step_halvings = 0;
    optimizer.set_params(strict);
    run_to_end(optimizer);
    const OptimizerState& s = optimizer.state();
    EXPECT_GE(s.recoveries.stuck_weight_phases, 1);
    EXPECT_GE(s.recoveries.restored_best, 1);
    EXPECT_EQ(s.phase, Phase::Done) << s.message;
    EXPECT_TRUE(s.converged) << s.message;
    const RestrictedPowerDiagram check = compute_restricted_power_diagram(optimizer.mesh(), optimizer.points(), optimizer.weights());
    EXPECT_LE(capacity_statistics(check.capacity, optimizer.targets()).relative_std, setup.params.capacity_tolerance);
}

// Algorithm 1's line 6 holds for the final phase too: after a vertex phase
// moved the points, the final weight phase starts from zero weights, whose
// Voronoi cells are far nearer their targets than the old weights' cells.
// Its first Newton step is that of a run started afresh from the moved
// points with zero weights.
TEST(CapacityOptimizer, TheFinalWeightPhaseAfterALloydStepStartsFromZeroWeights) {
    const LoadedMesh sphere = load_mesh(CCBN_ASSETS_DIR "/sphere966.off");
    OptimizerSetup setup = setup_for(500);
    setup.params.max_outer_iterations = 1;
    setup.params.max_vertex_iterations = 1;
    setup.params.noise_sigma = 0;
    CapacityOptimizer optimizer(sphere.mesh, setup);
    while (!optimizer.finished() && optimizer.state().vertex_iterations == 0) optimizer.step();
    ASSERT_EQ(optimizer.state().phase, Phase::Vertices);
    const std::vector<Vec3> moved = optimizer.points();
    const std::vector<double> old_weights = optimizer.weights();
    ASSERT_EQ(optimizer.state().empty_cells, 0) << "a state with an empty cell starts from zero anyway: the case tests nothing";
    optimizer.step();  // the round ends; the final phase takes its first Newton step
    ASSERT_EQ(optimizer.state().phase, Phase::FinalWeights);
    ASSERT_EQ(optimizer.points(), moved);

    OptimizerSetup afresh = setup;
    afresh.initial_points = moved;
    afresh.initial_weights.assign(moved.size(), 0.0);
    afresh.params.alpha1 = 1e-12;  // so that its weight phase does not end before a step
    CapacityOptimizer from_zero(sphere.mesh, afresh);
    from_zero.step();
    double largest = 0, largest_old = 0;
    for (size_t i = 0; i < moved.size(); ++i) {
        largest = std::max(largest, std::abs(from_zero.weights()[i]));
        largest_old = std::max(largest_old, std::abs(old_weights[i]));
    }
    ASSERT_GT(largest, 0);
    for (size_t i = 0; i < moved.size(); ++i)
        EXPECT_NEAR(optimizer.weights()[i], from_zero.weights()[i], 1e-9 * largest) << i;
    EXPECT_GT(largest_old, 0.1 * largest) << "the case tests nothing: the old weights are nearly zero";
}

// A Lloyd step with weights goes the whole way to the projected barycenters
// of the cells, however much a cell then holds under those weights: the next
// weight phase starts from zero weights. Fandisk, 1000 points, seed 3 has a
// step that leaves a cell 10.9 times its target, which a damping rule would
// shorten.
TEST(CapacityOptimizer, LloydStepsWithWeightsGoTheWholeWay) {
    const LoadedMesh fandisk = load_mesh(CCBN_ASSETS_DIR "/fandisk.off");
    CapacityOptimizer optimizer(fandisk.mesh, setup_for(1000, 3));
    const SurfaceProjector projector(fandisk.mesh);
    const double tolerance = 1e-9 * bounding_diagonal(fandisk.mesh);
    int steps = 0;
    double largest_error_after = 0;
    while (!optimizer.finished()) {
        const OptimizerState before = optimizer.state();
        const std::vector<Vec3> points = optimizer.points();
        const std::vector<double> weights = optimizer.weights();
        optimizer.step();
        const OptimizerState& after = optimizer.state();
        if (before.phase != Phase::Vertices || after.vertex_iterations == before.vertex_iterations) continue;
        ++steps;
        largest_error_after = std::max(largest_error_after, after.capacity_max_rel_err);
        const RestrictedPowerDiagram cells = compute_restricted_power_diagram(fandisk.mesh, points, weights);
        std::vector<Vec3> barycenters;
        for (size_t i = 0; i < points.size(); ++i) barycenters.push_back(cells.barycenter(static_cast<int>(i), points[i]));
        const std::vector<SurfacePoint> expected = projector.closest_all(barycenters);
        for (size_t i = 0; i < points.size(); ++i)
            ASSERT_LE((optimizer.points()[i] - expected[i].position).norm(), tolerance)
                << "point " << i << " of the vertex step at step " << after.step;
    }
    EXPECT_GE(steps, 2);
    EXPECT_GT(largest_error_after, 9.0) << "no step here blows a cell up: the case tests nothing";
    EXPECT_TRUE(optimizer.state().converged) << optimizer.state().message;
}

/// Weights alone (no vertex phase) on 20K random points of icosphere(5),
/// after `lloyd` Lloyd steps.
OptimizerSetup weights_alone_on_the_icosphere(int lloyd) {
    OptimizerSetup setup = setup_for(20000, 1);
    setup.params.init_lloyd_iterations = lloyd;
    setup.params.max_vertex_iterations = 0;
    setup.params.noise_vertex_iterations = 0;
    setup.params.max_outer_iterations = 1;
    return setup;
}

TEST(CapacityOptimizer, WeightsAloneFromRandomPointsTakeLongFirstSteps) {
    // Random points leave cells from a hundredth of their target to several
    // times it. The first-order Newton trial let the small ones swallow
    // their neighbours, so the first steps were cut to 1/4 and less; the
    // shaped trials (newton_trial_weights.h) go at least half the way, where
    // a phase this far from its targets starts (with first-order trials, a
    // quarter).
    CapacityOptimizer optimizer(test::icosphere(5), weights_alone_on_the_icosphere(0));
    ASSERT_GT(optimizer.state().capacity_max_rel_err, 2.0) << "the case has no small cells";
    optimizer.step();
    EXPECT_EQ(optimizer.state().phase, Phase::Weights);
    EXPECT_EQ(optimizer.state().line_search_halvings, 0);
    while (optimizer.step()) {
    }
    EXPECT_TRUE(optimizer.state().converged) << optimizer.state().message;
}

/// The first Newton step of weights_alone_on_the_icosphere(lloyd): the
/// capacities' relative std before and after it, and the diagrams and
/// halvings it took.
struct FirstWeightStep {
    double std_before, std_after;
    int diagrams, halvings;
};
FirstWeightStep first_weight_step(int lloyd) {
    CapacityOptimizer optimizer(test::icosphere(5), weights_alone_on_the_icosphere(lloyd));
    while (optimizer.state().phase != Phase::Weights) optimizer.step();
    const OptimizerState before = optimizer.state();
    optimizer.step();
    const OptimizerState& after = optimizer.state();
    return {before.capacity_rel_std, after.capacity_rel_std, after.rpd_evaluations - before.rpd_evaluations,
            after.line_search_halvings - before.line_search_halvings};
}

// From random points a full first step empties cells and its diagram is
// wasted: a phase far from its targets tries a half step first, which takes
// the residual to about half (a full step: about 0.3).
TEST(CapacityOptimizer, AWeightPhaseFarFromItsTargetsTriesAHalfStepFirst) {
    const FirstWeightStep far = first_weight_step(0);
    ASSERT_GT(far.std_before, 0.3);
    EXPECT_EQ(far.diagrams, 1);
    EXPECT_EQ(far.halvings, 0);
    EXPECT_NEAR(far.std_after / far.std_before, 0.5, 0.05);
    // Near its targets, after Lloyd steps, a phase tries the full step.
    const FirstWeightStep near = first_weight_step(10);
    ASSERT_LT(near.std_before, 0.2);
    EXPECT_EQ(near.halvings, 0);
    EXPECT_LT(near.std_after / near.std_before, 0.4);
}

}  // namespace
}  // namespace ccbn
