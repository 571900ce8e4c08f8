// The optimizer thread: commands between steps, immutable snapshots, clean
// shutdown (also run under ThreadSanitizer by .ci/run).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <tbb/global_control.h>
#include <thread>

#include "live/live_optimization.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

#if defined(__SANITIZE_THREAD__)
// TBB is not built with ThreadSanitizer, which cannot see its internal
// synchronization and reports every parallel_for. Under TSan the library's
// loops run on the calling thread, so what is checked is ccbn's own
// threads: the UI-side calls against the optimizer thread.
class SerialTbb : public ::testing::Environment {
public:
    void SetUp() override { limit_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, 1); }
    void TearDown() override { limit_.reset(); }

private:
    std::unique_ptr<tbb::global_control> limit_;
};
const auto* const kSerialTbb = ::testing::AddGlobalTestEnvironment(new SerialTbb);
#endif

std::shared_ptr<const SurfaceMesh> sphere() { return std::make_shared<const SurfaceMesh>(test::icosphere(3)); }

live::RunSettings settings(int n) {
    live::RunSettings s;
    s.n = n;
    return s;
}

TEST(LiveOptimization, RunsToTheEndWhileTheReaderPolls) {
    live::LiveOptimization live(sphere(), settings(200), scene::SceneStyle{});
    auto first = live.latest();
    ASSERT_TRUE(first && first->scene);
    EXPECT_EQ(first->state.step, 0);
    live.start();
    std::uint64_t last_version = first->version;
    int last_step = 0;
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    std::shared_ptr<const live::Snapshot> snap = first;
    while (!(snap->state.phase == Phase::Done || snap->state.phase == Phase::Failed) &&
           std::chrono::steady_clock::now() < deadline) {
        snap = live.latest();  // what a frame does: never waits
        EXPECT_GE(snap->version, last_version);
        EXPECT_GE(snap->state.step, last_step);
        EXPECT_EQ(snap->points.size(), 200u);
        EXPECT_EQ(snap->scene->version, snap->version);
        last_version = snap->version;
        last_step = snap->state.step;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_EQ(snap->state.phase, Phase::Done) << snap->state.message;
    EXPECT_TRUE(snap->state.converged);
    EXPECT_FALSE(live.wait_newer(snap->version, 0.5)->running);
}

/// Polls until the run ends (Done or Failed) or a minute passes.
std::shared_ptr<const live::Snapshot> run_to_end(live::LiveOptimization& live) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    std::shared_ptr<const live::Snapshot> snap = live.latest();
    while (!(snap->state.phase == Phase::Done || snap->state.phase == Phase::Failed) &&
           std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        snap = live.latest();
    }
    return snap;
}

TEST(LiveOptimization, APaintedDensityIsTakenUpWarmFromTheCurrentPoints) {
    auto mesh = sphere();
    live::LiveOptimization live(mesh, settings(200), scene::SceneStyle{});
    live.start();
    auto before = run_to_end(live);
    ASSERT_EQ(before->state.phase, Phase::Done) << before->state.message;

    // Three times the density on the upper half: its points must own three
    // times the area each, measured with the new density.
    auto painted = std::make_shared<SurfaceMesh>(*mesh);
    for (size_t v = 0; v < painted->positions.size(); ++v)
        if (painted->positions[v].z() > 0) painted->density[v] = 3.0;
    live.set_density(painted, true);
    auto warm = live.wait_newer(before->version, 10);
    EXPECT_EQ(warm->state.phase, Phase::Weights) << "a warm start goes straight to a weight phase";
    ASSERT_EQ(warm->points.size(), before->points.size());
    double moved = 0;  // projected onto the surface again: rounding only
    for (size_t i = 0; i < warm->points.size(); ++i) moved = std::max(moved, (warm->points[i] - before->points[i]).norm());
    EXPECT_LT(moved, 1e-12) << "from the points where the run ended";
    live.start();
    auto after = run_to_end(live);
    ASSERT_EQ(after->state.phase, Phase::Done) << after->state.message;
    EXPECT_TRUE(after->state.converged);
    const double mass = density_integral(*painted);
    EXPECT_NEAR(after->diagram.total_capacity(), mass, 1e-9 * mass);
    for (size_t i = 0; i < after->targets.size(); ++i) EXPECT_NEAR(after->targets[i], mass / 200, 1e-12 * mass);
    int upper_before = 0, upper_after = 0;
    for (const Vec3& p : before->points) upper_before += p.z() > 0;
    for (const Vec3& p : after->points) upper_after += p.z() > 0;
    EXPECT_GT(upper_after, upper_before + 40) << "the points moved to where the density is higher";
}

TEST(LiveOptimization, PointEditsChangeThePointListAndTheRunGoesOn) {
    live::LiveOptimization live(sphere(), settings(100), scene::SceneStyle{});
    auto start = live.latest();
    const Vec3 moved = start->points[5] * 0.999, added = start->points[7] * 1.001;
    live.edit_points({PointEdit::Kind::Move, 5, start->points[5], moved});
    live.edit_points({PointEdit::Kind::Add, 100, added, added});
    live.edit_points({PointEdit::Kind::Delete, 0, start->points[0], start->points[0]});
    // Paused: once the three edits are in, no newer snapshot comes.
    std::shared_ptr<const live::Snapshot> edited = start;
    for (auto next = live.wait_newer(edited->version, 2); next->version > edited->version;
         next = live.wait_newer(edited->version, 1))
        edited = next;
    ASSERT_EQ(edited->points.size(), 100u) << "100 + 1 added - 1 deleted";
    // Point 0 is gone: the others moved down one place; the added one is last.
    // (Back on the faceted sphere: within its facets' depth of where they were put.)
    EXPECT_LT((edited->points[4] - moved).norm(), 1e-2) << "point 5, moved, is now number 4";
    EXPECT_NE(edited->points[4], start->points[4]);
    EXPECT_LT((edited->points[99] - added).norm(), 1e-2);
    EXPECT_EQ(edited->points[1], start->points[2]);
    EXPECT_EQ(edited->targets.size(), 100u);
    live.start();
    auto done = run_to_end(live);
    EXPECT_EQ(done->state.phase, Phase::Done) << done->state.message;
    EXPECT_TRUE(done->state.converged);
}

TEST(LiveOptimization, PinsFollowPointEditsWhateverArrivesTogether) {
    // As the viewer does: each edit of the point list goes with the pin list
    // after it. Sent back to back, they reach the optimizer thread in
    // batches cut anywhere between edits.
    live::LiveOptimization live(sphere(), settings(100), scene::SceneStyle{});
    auto start = live.latest();
    std::vector<char> pins(100, 0);
    pins[10] = 1;
    live.set_pinned(pins);
    for (int k = 0; k < 20; ++k) {
        const Vec3 at = start->points[50 + k] * 1.001;
        pins.insert(pins.begin(), 0);
        live.edit_points({PointEdit::Kind::Add, 0, at, at}, pins);
    }
    pins.erase(pins.begin() + 5);
    live.edit_points({PointEdit::Kind::Delete, 5, start->points[5], start->points[5]}, pins);
    std::shared_ptr<const live::Snapshot> edited = start;
    for (auto next = live.wait_newer(edited->version, 2); next->version > edited->version;
         next = live.wait_newer(edited->version, 1))
        edited = next;
    ASSERT_EQ(edited->points.size(), 119u);
    ASSERT_EQ(edited->pinned.size(), 119u);
    EXPECT_EQ(std::count(edited->pinned.begin(), edited->pinned.end(), 1), 1);
    EXPECT_EQ(edited->pinned[29], 1) << "point 10, 20 added before it and one deleted before it";
}

TEST(LiveOptimization, AStartSentWhileAnEditIsAppliedIsNotLost) {
    // The viewer's undo-then-run: the optimizer thread is still rebuilding
    // the optimizer for the edit (a diagram of all points) when start()
    // comes. The batch it is on was not running; ending it must not take
    // the newer start back.
    live::LiveOptimization live(sphere(), settings(3000), scene::SceneStyle{});
    auto start = live.latest();
    for (int k = 0; k < 5; ++k) {
        live.edit_points({PointEdit::Kind::Move, k, start->points[k], start->points[k] * 0.999});
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    live.start();
    auto done = run_to_end(live);
    EXPECT_EQ(done->state.phase, Phase::Done) << "stuck at step " << done->state.step << ": the start was lost";
}

TEST(LiveOptimization, StepPauseResetAndParameters) {
    live::LiveOptimization live(sphere(), settings(150), scene::SceneStyle{});
    auto v0 = live.latest()->version;
    live.step();
    auto s1 = live.wait_newer(v0, 10);
    EXPECT_EQ(s1->state.step, 1);
    EXPECT_FALSE(s1->running);
    // Paused: nothing new arrives.
    EXPECT_EQ(live.wait_newer(s1->version, 0.3)->version, s1->version);

    live.step_vertices();
    auto s2 = live.wait_newer(s1->version, 10);
    EXPECT_EQ(s2->state.step, 2);

    OptimizerParams p = s2->settings.params;
    p.alpha1 = 0.05;
    live.set_params(p);
    auto s3 = live.wait_newer(s2->version, 10);
    EXPECT_EQ(s3->settings.params.alpha1, 0.05);
    EXPECT_EQ(s3->state.step, 2);  // a parameter change alone does not step

    live.reset(90, 4);
    auto s4 = live.wait_newer(s3->version, 10);
    EXPECT_EQ(s4->points.size(), 90u);
    EXPECT_EQ(s4->state.step, 0);
    EXPECT_EQ(s4->settings.params.alpha1, 0.05);  // parameters survive a reset
}

TEST(LiveOptimization, BadParametersShowAsAnErrorAndTheRunGoesOn) {
    live::LiveOptimization live(sphere(), settings(100), scene::SceneStyle{});
    auto v0 = live.latest()->version;
    OptimizerParams bad;
    bad.alpha1 = -1;
    live.set_params(bad);
    auto s = live.wait_newer(v0, 10);
    EXPECT_NE(s->error.find("--alpha1"), std::string::npos);
    live.step();
    EXPECT_EQ(live.wait_newer(s->version, 10)->state.step, 1);
}

TEST(LiveOptimization, DestroyedWhileRunning) {
    auto live = std::make_unique<live::LiveOptimization>(sphere(), settings(400), scene::SceneStyle{});
    live->start();
    auto running = live->wait_newer(live->latest()->version, 30);
    EXPECT_GE(running->state.step, 1);
    auto start = std::chrono::steady_clock::now();
    live.reset();  // joins between two steps: must neither hang nor crash
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

}  // namespace
}  // namespace ccbn
