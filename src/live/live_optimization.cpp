#include "live/live_optimization.h"

#include <tbb/parallel_invoke.h>
#include <chrono>

#include "scene/preview_mesh.h"

namespace ccbn::live {
namespace {

double valence6_share(const RestrictedPowerDiagram& rpd) {
    int six = 0, counted = 0;
    for (size_t i = 0; i < rpd.valence.size(); ++i) {
        if (rpd.capacity[i] <= 0) continue;
        ++counted;
        six += rpd.valence[i] == 6;
    }
    return counted ? double(six) / counted : 0.0;
}

}  // namespace

static int optimizer_threads(int requested) {
    if (requested > 0) return requested;
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
}

WarmStart LiveOptimization::current_state() const {
    return {optimizer_->points(), optimizer_->weights(), optimizer_->pinned(), std::nullopt};  // edits begin a weight phase
}

std::unique_ptr<CapacityOptimizer> LiveOptimization::make_optimizer(const RunSettings& settings,
                                                                    const WarmStart* start) const {
    OptimizerSetup setup;
    setup.n = settings.n;
    setup.seed = settings.seed;
    setup.params = settings.params;
    setup.keep_geometry = true;  // the snapshots draw the cells
    setup.features = settings.features;
    setup.abandon = &quitting_;
    if (start) {
        setup.initial_points = start->points;
        setup.initial_weights = start->weights;
        setup.pinned = start->pinned;
        setup.resume = start->progress;
    }
    if (!settings.classes.ratios.empty()) {
        // The same assignment for the same n and shares: a warm start keeps each point's class.
        setup.point_class = assign_classes(settings.n, settings.classes.shares);
        for (int c : setup.point_class) setup.target_ratio.push_back(settings.classes.ratios[c]);
    }
    return std::make_unique<CapacityOptimizer>(mesh_, setup);
}

LiveOptimization::LiveOptimization(std::shared_ptr<const SurfaceMesh> mesh, RunSettings settings,
                                   scene::SceneStyle style, const WarmStart* start)
    : mesh_(std::move(mesh)), settings_(settings), style_(style) {
    arena_ = std::make_unique<tbb::task_arena>(optimizer_threads(settings_.threads));
    // The first snapshot is published here, so latest() is never empty.
    arena_->execute([&] {
        tbb::parallel_invoke([&] { optimizer_ = make_optimizer(settings_, start); },
                             [&] { preview_mesh_ = std::make_shared<const SurfaceMesh>(scene::preview_mesh(*mesh_)); });
    });
    publish();
    thread_ = std::thread([this] { thread_main(); });
}

LiveOptimization::~LiveOptimization() {
    quitting_ = true;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_.quit = true;
    }
    changed_.notify_all();
    thread_.join();
}

void LiveOptimization::start() {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.running = true;
    ++pending_.starts;
    changed_.notify_all();
}

void LiveOptimization::pause() {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.running = false;
    pending_.manual = Manual::None;
    changed_.notify_all();
}

void LiveOptimization::step() {
    request_manual(Manual::Step);
}
void LiveOptimization::step_weights() {
    request_manual(Manual::Weights);
}
void LiveOptimization::step_vertices() {
    request_manual(Manual::Vertices);
}

void LiveOptimization::request_manual(Manual manual) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.running = false;  // a manual step pauses the run
    pending_.manual = manual;
    changed_.notify_all();
}

void LiveOptimization::reset(int n, std::uint64_t seed, const PointClasses& classes) {
    std::lock_guard<std::mutex> lock(mutex_);
    RunSettings next = pending_.reset.value_or(latest()->settings);
    next.n = n;
    next.seed = seed;
    next.classes = classes;
    next.params = pending_.params.value_or(latest()->settings.params);
    pending_.reset = next;
    pending_.running = false;
    pending_.manual = Manual::None;
    changed_.notify_all();
}

void LiveOptimization::set_params(const OptimizerParams& params) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.params = params;
    changed_.notify_all();
}

void LiveOptimization::set_density(std::shared_ptr<const SurfaceMesh> mesh, bool warm) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.density_mesh = std::move(mesh);
    pending_.warm = warm;
    changed_.notify_all();
}

void LiveOptimization::set_pinned(std::vector<char> pinned) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.pinned = std::move(pinned);
    changed_.notify_all();
}

void LiveOptimization::set_features(std::shared_ptr<const FeatureCurves> features) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.features = std::move(features);
    changed_.notify_all();
}

void LiveOptimization::edit_points(const PointEdit& edit, std::optional<std::vector<char>> pinned_after) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.point_edits.push_back(edit);
    if (pinned_after) pending_.pinned = std::move(*pinned_after);
    changed_.notify_all();
}

void LiveOptimization::apply_point_edits(const std::vector<PointEdit>& edits) {
    WarmStart state = current_state();
    if (state.pinned.empty()) state.pinned.assign(state.points.size(), 0);
    for (const PointEdit& e : edits) {
        const int n = static_cast<int>(state.points.size());
        if (e.kind == PointEdit::Kind::Move && e.index >= 0 && e.index < n) {
            state.points[e.index] = e.to;
        } else if (e.kind == PointEdit::Kind::Add && e.index >= 0 && e.index <= n) {
            state.points.insert(state.points.begin() + e.index, e.to);
            state.weights.insert(state.weights.begin() + e.index, e.weight);
            state.pinned.insert(state.pinned.begin() + e.index, e.pinned);
        } else if (e.kind == PointEdit::Kind::Delete && e.index >= 0 && e.index < n && n > 1) {
            state.points.erase(state.points.begin() + e.index);
            state.weights.erase(state.weights.begin() + e.index);
            state.pinned.erase(state.pinned.begin() + e.index);
        }
    }
    settings_.n = static_cast<int>(state.points.size());
    optimizer_ = make_optimizer(settings_, &state);
}

void LiveOptimization::restart_warm() {
    const WarmStart state = current_state();
    optimizer_ = make_optimizer(settings_, &state);
}

void LiveOptimization::set_style(const scene::SceneStyle& style) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.style = style;
    changed_.notify_all();
}

std::shared_ptr<const Snapshot> LiveOptimization::wait_newer(std::uint64_t version, double seconds) const {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return latest()->version > version; });
    return latest();
}

void LiveOptimization::thread_main() {
    for (;;) {
        Pending work;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [&] { return pending_.has_work(); });
            work = pending_;
            // Commands are consumed; the running flag persists until paused.
            pending_.manual = Manual::None;
            pending_.reset.reset();
            pending_.params.reset();
            pending_.style.reset();
            pending_.density_mesh.reset();
            pending_.pinned.reset();
            pending_.point_edits.clear();
            pending_.features.reset();
        }
        if (work.quit) return;
        std::string error;
        try {
            arena_->execute([&] {
                if (work.density_mesh) {
                    mesh_ = work.density_mesh;
                    if (work.warm && !work.reset) restart_warm();
                }
                if (work.reset) {
                    optimizer_ = make_optimizer(*work.reset);
                    settings_ = *work.reset;
                }
                // A waiting pin list is of the points after every edit sent
                // before it (edit_points takes both at once), so it comes
                // after this batch's edits.
                if (!work.point_edits.empty() && !work.reset) apply_point_edits(work.point_edits);
                if (work.pinned && !work.reset) optimizer_->set_pinned(*work.pinned);
                if (work.features) {
                    settings_.features = *work.features;
                    if (work.reset) optimizer_ = make_optimizer(settings_);  // the reset's new points, with the curves
                    else restart_warm();
                }
                if (work.params) {
                    optimizer_->set_params(*work.params);
                    settings_.params = *work.params;
                }
                if (work.style) style_ = *work.style;
                running_ = work.running;
                switch (work.manual) {
                    case Manual::Step:
                        optimizer_->step();
                        break;
                    case Manual::Weights:
                        optimizer_->manual_weight_step();
                        break;
                    case Manual::Vertices:
                        optimizer_->manual_vertex_step();
                        break;
                    case Manual::None:
                        if (running_ && !optimizer_->step()) running_ = false;
                }
            });
        } catch (const std::exception& e) {
            error = e.what();
            running_ = false;
        }
        // Abandoned (RunAbandoned) or done: no one is left to see a
        // snapshot, which takes seconds to build at 1M.
        if (quitting_) return;
        if (!running_) {
            // The run ended, failed or was never on. A start() that came
            // while this batch ran is newer than that: it stands.
            std::lock_guard<std::mutex> lock(mutex_);
            if (pending_.starts == work.starts) pending_.running = false;
        }
        publish(error);
    }
}

void LiveOptimization::publish(const std::string& error) {
    auto snapshot = std::make_shared<Snapshot>();
    snapshot->version = ++version_;
    snapshot->settings = settings_;
    snapshot->points = optimizer_->points();
    snapshot->faces = optimizer_->point_triangles();
    snapshot->weights = optimizer_->weights();
    snapshot->targets = optimizer_->targets();
    snapshot->point_class = optimizer_->point_class();
    snapshot->pinned = optimizer_->pinned();
    snapshot->diagram = optimizer_->diagram();
    snapshot->state = optimizer_->state();
    snapshot->running = running_;
    snapshot->valence6_share = valence6_share(snapshot->diagram);
    snapshot->error = error;
    scene::SceneData data;
    data.mesh = mesh_.get();
    data.sites = &snapshot->points;
    data.rpd = &snapshot->diagram;
    data.target_capacity = &snapshot->targets;
    if (!snapshot->point_class.empty()) data.site_class = &snapshot->point_class;
    if (!snapshot->pinned.empty()) data.pinned = &snapshot->pinned;
    data.features = settings_.features.get();
    data.preview_mesh = preview_mesh_.get();
    auto scene = std::make_shared<render::Scene>(scene::build_scene(data, style_));
    snapshot->scene = std::move(scene);
    {
        std::lock_guard<std::mutex> lock(mutex_);  // pairs with wait_newer
        std::atomic_store(&latest_, std::shared_ptr<const Snapshot>(std::move(snapshot)));
    }
    changed_.notify_all();
}

}  // namespace ccbn::live
