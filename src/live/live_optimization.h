#pragma once
// The optimizer on a background thread, for the viewer. The UI sends
// commands (start, pause, step, reset, new parameters or style) that the
// thread picks up between two steps, and reads the newest immutable
// snapshot without ever waiting for a step to finish.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tbb/task_arena.h>
#include <thread>

#include "edit/edit_history.h"
#include "optimize/capacity_optimizer.h"
#include "sampling/point_classes.h"
#include "render/scene.h"
#include "scene/scene_builder.h"

namespace ccbn::live {

struct RunSettings {
    int n = 2000;
    std::uint64_t seed = 1;
    OptimizerParams params;
    PointClasses classes;  ///< multi-capacity; no ratios: one class
    std::shared_ptr<const FeatureCurves> features;  ///< sharp features of the mesh, or null
    /// Worker threads of the optimizer; 0: all cores but one, so that the
    /// render loop keeps a core (software GL renders on the CPU too).
    int threads = 0;
};

/// Where a run starts instead of random points: a reopened session.
struct WarmStart {
    std::vector<Vec3> points;
    std::vector<double> weights;  ///< one per point
    std::vector<char> pinned;     ///< one per point, or empty
    /// Where the run goes on (a reopened session); none: a weight phase.
    std::optional<RunProgress> progress;
};

/// Everything a frame needs, frozen after one step.
struct Snapshot {
    std::uint64_t version = 0;
    RunSettings settings;
    std::vector<Vec3> points;
    std::vector<int> faces;          ///< the mesh triangle of each point
    std::vector<double> weights;
    std::vector<double> targets;
    std::vector<int> point_class;    ///< empty with one class
    std::vector<char> pinned;        ///< empty when none is pinned
    RestrictedPowerDiagram diagram;  ///< with cell polygons
    OptimizerState state;
    bool running = false;
    double valence6_share = 0;
    std::shared_ptr<const render::Scene> scene;  ///< built with the style of the time
    std::string error;                           ///< a failed reset or step, for the panel
};

class LiveOptimization {
public:
    LiveOptimization(std::shared_ptr<const SurfaceMesh> mesh, RunSettings settings, scene::SceneStyle style,
                     const WarmStart* start = nullptr);
    ~LiveOptimization();  ///< stops the thread and joins it
    LiveOptimization(const LiveOptimization&) = delete;
    LiveOptimization& operator=(const LiveOptimization&) = delete;

    void start();
    void pause();
    void step();         ///< one step of Algorithm 1, then pause
    void step_weights(); ///< one Newton iteration, then pause
    void step_vertices();///< one vertex iteration, then pause
    void reset(int n, std::uint64_t seed, const PointClasses& classes = {});
    void set_params(const OptimizerParams& params);
    /// The same mesh with another density (painted). `warm`: the run goes on
    /// from its points and weights towards the new targets, with a weight
    /// phase; otherwise the new density waits for the next reset.
    void set_density(std::shared_ptr<const SurfaceMesh> mesh, bool warm);
    /// One flag per point (or empty): pinned points stay put in vertex phases.
    void set_pinned(std::vector<char> pinned);
    /// New sharp feature curves (null: none): the run goes on from its
    /// points and weights, holding points on the new curves.
    void set_features(std::shared_ptr<const FeatureCurves> features);
    /// A point moved, added or deleted (in the order given): the run goes
    /// on from the edited points and weights (a new point's weight is 0),
    /// and n and the targets follow. `pinned_after`, when given, is the pin
    /// list of the points after this edit, taken with it in one step (a
    /// separate set_pinned could reach the optimizer thread before the edit).
    void edit_points(const PointEdit& edit, std::optional<std::vector<char>> pinned_after = std::nullopt);
    void set_style(const scene::SceneStyle& style);

    /// The newest snapshot (never null after construction); lock-free for the caller.
    std::shared_ptr<const Snapshot> latest() const { return std::atomic_load(&latest_); }
    /// Blocks until a snapshot newer than `version` exists or `seconds` pass (tests, scripts).
    std::shared_ptr<const Snapshot> wait_newer(std::uint64_t version, double seconds) const;

private:
    enum class Manual { None, Step, Weights, Vertices };
    struct Pending {
        bool quit = false;
        bool running = false;
        std::uint64_t starts = 0;  ///< start() calls: a stop may only undo the starts it saw
        Manual manual = Manual::None;
        std::optional<RunSettings> reset;
        std::optional<OptimizerParams> params;
        std::optional<scene::SceneStyle> style;
        std::shared_ptr<const SurfaceMesh> density_mesh;
        bool warm = false;
        std::optional<std::vector<char>> pinned;
        std::vector<PointEdit> point_edits;
        std::optional<std::shared_ptr<const FeatureCurves>> features;
        bool has_work() const {
            return quit || running || manual != Manual::None || reset || params || style || density_mesh || pinned ||
                   !point_edits.empty() || features;
        }
    };

    void request_manual(Manual manual);
    /// A new run of `settings`, from random points or from `start`.
    std::unique_ptr<CapacityOptimizer> make_optimizer(const RunSettings& settings, const WarmStart* start = nullptr) const;
    /// The current run's points, weights and pins.
    WarmStart current_state() const;
    void apply_point_edits(const std::vector<PointEdit>& edits);
    /// A new run of settings_ from the current points, weights and pins.
    void restart_warm();
    void thread_main();
    void publish(const std::string& error = "");

    std::shared_ptr<const SurfaceMesh> mesh_;
    /// The coarse copy drawn while the camera moves; a density edit keeps the
    /// geometry, so it stays.
    std::shared_ptr<const SurfaceMesh> preview_mesh_;
    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    Pending pending_;  ///< guarded by mutex_
    /// Set by the destructor: the step in progress ends at its next diagram
    /// (OptimizerSetup::abandon) and nothing more is published.
    std::atomic<bool> quitting_{false};

    // Owned by the worker thread only.
    std::unique_ptr<CapacityOptimizer> optimizer_;
    std::unique_ptr<tbb::task_arena> arena_;  ///< where the optimizer's parallel loops run
    RunSettings settings_;
    scene::SceneStyle style_;
    bool running_ = false;
    std::uint64_t version_ = 0;

    std::shared_ptr<const Snapshot> latest_;  ///< atomic_load / atomic_store only
    std::thread thread_;
};

}  // namespace ccbn::live
