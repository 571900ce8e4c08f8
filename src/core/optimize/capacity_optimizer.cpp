#include "optimize/capacity_optimizer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "analysis/capacity_statistics.h"
#include "sampling/random_surface_points.h"
#include "util/errors.h"
#include "util/stopwatch.h"

namespace ccbn {
namespace {

// More points than this per triangle vertex is no longer sampling a surface.
constexpr int kMaxPointsPerVertex = 64;
// The points are held in the mesh's own coordinates, which far from the
// origin step coarsely: points snapped to a grid of a quarter of their
// spacing are no longer blue noise, and nearer the spacing they no longer
// lie on the surface either (one triangle 1e15 from the origin, 50 points,
// steps of 1.25 spacings: the weight phases stalled at a relative capacity
// std of 4; at 1e14, 1000 points, 0.7 spacings, the same; 300 points, 0.38
// spacings, still converged).
constexpr double kMaxCoordinateStep = 0.25;  ///< in point spacings
// A weight phase that starts with its capacities' relative std above this
// tries a half step first. From random points (std about 0.5), a full
// first Newton step emptied cells, and its diagram was wasted, in 33 of 36
// runs: bunny00, elephant, knot1 and mushroom at 10K and 30K sites, and
// those and camel, fandisk at 100K, seeds 1-3 or 1-2; also 1M on bunny00.
// The 3 that passed took a step of 0.28 of the residual, where a half step
// takes 0.49. After a vertex phase, with the weights reset, the std was
// 0.07 on elephant, whose full step then passed.
constexpr double kFarFromTargets = 0.2;

std::string scientific(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

}  // namespace

const char* to_string(Phase phase) {
    switch (phase) {
        case Phase::Initializing: return "init";
        case Phase::Weights: return "weights";
        case Phase::Vertices: return "vertices";
        case Phase::FinalWeights: return "final-weights";
        case Phase::Randomizing: return "randomize";
        case Phase::Done: return "done";
        case Phase::Failed: return "failed";
    }
    return "?";
}

std::optional<Phase> parse_phase(const std::string& name) {
    for (Phase phase : {Phase::Initializing, Phase::Weights, Phase::Vertices, Phase::FinalWeights, Phase::Randomizing,
                        Phase::Done, Phase::Failed})
        if (name == to_string(phase)) return phase;
    return std::nullopt;
}

std::string point_count_text_problem(std::string_view text) {
    const std::string_view digits = text.substr(text.rfind('+', 0) == 0 ? 1 : 0);
    long long count = 0;
    const auto [rest, error] = std::from_chars(digits.data(), digits.data() + digits.size(), count);
    if (digits.empty() || rest != digits.data() + digits.size() || error == std::errc::invalid_argument)
        return "'" + std::string(text) + "' is not a whole number";
    const bool out_of_range = error == std::errc::result_out_of_range;
    if (digits.front() == '-' || (!out_of_range && count < 1)) return "the number of points must be at least 1";
    if (out_of_range || count > kMaxPointCount)
        return std::string(text) + " points are more than ccbn takes (at most " + std::to_string(kMaxPointCount) + ")";
    return "";
}

void validate_point_count(const SurfaceMesh& mesh, int n) {
    if (n < 1) throw InputError("-n", "the number of points must be at least 1");
    if (n > kMaxPointCount || n > static_cast<long>(kMaxPointsPerVertex) * std::max(mesh.vertex_count(), 16))
        throw InputError("-n", std::to_string(n) + " points are more than this mesh (" +
                                   std::to_string(mesh.vertex_count()) + " vertices) can hold sensibly");
    double farthest = 0;
    for (const Vec3& p : mesh.positions) farthest = std::max(farthest, p.cwiseAbs().maxCoeff());
    const double step = std::nextafter(farthest, INFINITY) - farthest;
    const double spacing = std::sqrt(surface_area(mesh) / n);
    if (step > kMaxCoordinateStep * spacing)
        throw InputError("-n", std::to_string(n) + " points on this mesh lie about " + scientific(spacing) +
                                   " apart, but its coordinates (up to " + scientific(farthest) +
                                   ") are held in steps of " + scientific(step) +
                                   ": move the mesh nearer the origin, or ask for fewer points");
}

CapacityOptimizer::CapacityOptimizer(std::shared_ptr<const SurfaceMesh> mesh_ptr, OptimizerSetup setup)
    : mesh_ptr_(std::move(mesh_ptr)), mesh_(*mesh_ptr_), setup_(std::move(setup)) {
    const SurfaceMesh& mesh = mesh_;
    validate(setup_.params);
    const int n = setup_.initial_points.empty() ? setup_.n : static_cast<int>(setup_.initial_points.size());
    setup_.n = n;
    validate_point_count(mesh, n);
    if (!setup_.target_ratio.empty() && static_cast<int>(setup_.target_ratio.size()) != n)
        throw InputError("targets", "one target ratio per point is needed");
    for (double r : setup_.target_ratio)
        if (!(r > 0) || !std::isfinite(r)) throw InputError("targets", "target ratios must be positive");
    if (!setup_.point_class.empty() && static_cast<int>(setup_.point_class.size()) != n)
        throw InputError("classes", "one class per point is needed");
    if (!setup_.pinned.empty() && static_cast<int>(setup_.pinned.size()) != n)
        throw InputError("pinned", "one pin flag per point is needed");
    if (!setup_.initial_weights.empty() && static_cast<int>(setup_.initial_weights.size()) != n)
        throw InputError("weights", "one initial weight per initial point is needed");
    for (double w : setup_.initial_weights)
        if (!std::isfinite(w)) throw InputError("weights", "initial weights must be finite numbers");
    total_mass_ = density_integral(mesh);
    mean_cell_area_ = surface_area(mesh) / n;
    start();
}

void CapacityOptimizer::set_params(const OptimizerParams& params) {
    validate(params);
    if (params.vertex_step != setup_.params.vertex_step) lbfgs_.clear();
    setup_.params = params;
    const int n = setup_.n;
    state_.delta_w = params.alpha1 / n * std::pow(total_mass_, params.theta1);
    state_.delta_x = params.alpha2 / n * std::pow(total_mass_, params.theta2);
}

void CapacityOptimizer::set_pinned(std::vector<char> pinned) {
    if (!pinned.empty() && static_cast<int>(pinned.size()) != setup_.n)
        throw InputError("pinned", "one pin flag per point is needed");
    setup_.pinned = std::move(pinned);
    lbfgs_.clear();  // its curvature pairs were taken with other points free
}

void CapacityOptimizer::reset(std::uint64_t seed) {
    setup_.seed = seed;
    setup_.initial_points.clear();
    setup_.initial_weights.clear();
    start();
}

void CapacityOptimizer::start() {
    const int n = setup_.n;
    state_ = OptimizerState{};
    best_ = BestState{};
    set_params(setup_.params);
    std::vector<SurfacePoint> initial =
        setup_.initial_points.empty() ? initial_points() : projector().closest_all(setup_.initial_points);
    points_.clear();
    point_triangle_.clear();
    // Given points already on the surface (a saved session, the viewer's
    // warm start) are kept bit for bit; the projection names their triangle.
    const double on_surface = 1e-12 * bounding_diagonal(mesh_);
    for (size_t i = 0; i < initial.size(); ++i) {
        const bool keep = i < setup_.initial_points.size() &&
                          (setup_.initial_points[i] - initial[i].position).norm() <= on_surface;
        points_.push_back(keep ? setup_.initial_points[i] : initial[i].position);
        point_triangle_.push_back(initial[i].triangle);
    }
    const bool warm = !setup_.initial_weights.empty();
    if (warm) weights_ = setup_.initial_weights;
    else weights_.assign(n, 0.0);
    double ratio_sum = 0;
    for (int i = 0; i < n; ++i) ratio_sum += setup_.target_ratio.empty() ? 1.0 : setup_.target_ratio[i];
    targets_.resize(n);
    for (int i = 0; i < n; ++i)
        targets_[i] = (setup_.target_ratio.empty() ? 1.0 : setup_.target_ratio[i]) * total_mass_ / ratio_sum;
    lbfgs_.clear();
    update_diagram();
    if (warm && setup_.resume) resume(*setup_.resume);
    else if (warm || setup_.params.init_lloyd_iterations == 0) start_weight_phase(Phase::Weights, warm);
    record_history();
}

std::vector<SurfacePoint> CapacityOptimizer::initial_points() const {
    auto on_surface = [](const std::vector<SurfaceSample>& samples) {
        std::vector<SurfacePoint> points;
        for (const SurfaceSample& s : samples) points.push_back({s.position, s.triangle});
        return points;
    };
    if (setup_.point_class.empty()) return on_surface(random_surface_samples(mesh_, setup_.n, setup_.seed));
    // Paper Section 4.1: each class is sampled on its own, so no class
    // starts clustered where another happened to fall.
    int classes = *std::max_element(setup_.point_class.begin(), setup_.point_class.end()) + 1;
    std::vector<SurfacePoint> points(setup_.n);
    for (int c = 0; c < classes; ++c) {
        std::vector<int> members;
        for (int i = 0; i < setup_.n; ++i)
            if (setup_.point_class[i] == c) members.push_back(i);
        std::vector<SurfacePoint> drawn =
            on_surface(random_surface_samples(mesh_, static_cast<int>(members.size()), setup_.seed + 7919 * c));
        for (size_t k = 0; k < members.size(); ++k) points[members[k]] = drawn[k];
    }
    return points;
}

const SurfaceProjector& CapacityOptimizer::projector() {
    if (!projector_) projector_ = std::make_unique<SurfaceProjector>(mesh_);
    return *projector_;
}

bool CapacityOptimizer::step() {
    if (finished()) return false;
    auto start_time = Clock::now();
    double accounted = state_.timings.rpd + state_.timings.linear_solve + state_.timings.projection;
    try {
        switch (state_.phase) {
            case Phase::Initializing: step_initializing(); break;
            case Phase::Weights:
            case Phase::FinalWeights: step_weights(); break;
            case Phase::Vertices: step_vertices(); break;
            case Phase::Randomizing:
                // Then "run the optimization again": the loop of Algorithm 1
                // from the perturbed points, whose capacity constraint keeps
                // them from settling back into the hexagons.
                randomize_regular_points();
                state_.outer_iteration = 0;
                start_weight_phase(Phase::Weights);
                break;
            default: state_.phase = Phase::Done;
        }
    } catch (const SolverError& e) {
        finish_short(e.what());
    }
    ++state_.step;
    state_.last_step_seconds = seconds_since(start_time);
    double measured = state_.timings.rpd + state_.timings.linear_solve + state_.timings.projection - accounted;
    state_.timings.other += std::max(0.0, state_.last_step_seconds - measured);
    record_history();
    return !finished();
}

void CapacityOptimizer::manual_weight_step() {
    try {
        if (newton_iteration()) ++state_.step;
    } catch (const SolverError& e) {
        finish_short(e.what());
    }
    record_history();
}

void CapacityOptimizer::stop(const std::string& why) {
    if (finished()) return;
    finish_short(why);
    record_history();
}

void CapacityOptimizer::manual_vertex_step() {
    if (setup_.params.vertex_step == VertexStep::Lloyd) lloyd_iteration();
    else lbfgs_iteration();
    ++state_.step;
    record_history();
}

void CapacityOptimizer::resume(const RunProgress& at) {
    state_.init_iterations = at.init_iterations;
    state_.outer_iteration = at.outer_iteration;
    state_.randomize_rounds = at.randomize_rounds;
    switch (at.phase) {
        case Phase::Initializing:
            if (state_.init_iterations < setup_.params.init_lloyd_iterations) break;  // more Lloyd steps to go
            start_weight_phase(Phase::Weights);
            break;
        case Phase::Vertices:
        case Phase::Randomizing:
            // The weights are those the phase works with: nothing to redo.
            state_.phase = at.phase;
            break;
        case Phase::Done:
            // A finished run stays finished unless the tolerances it reached
            // were tightened since; a run that stopped short tries again.
            if (at_tolerance()) {
                state_.converged = true;
                state_.phase = Phase::Done;
                break;
            }
            [[fallthrough]];
        case Phase::FinalWeights:
        case Phase::Failed: start_weight_phase(Phase::FinalWeights, true); break;
        case Phase::Weights: start_weight_phase(Phase::Weights, true); break;
    }
    // The phase's iteration count bounds it (max weight, vertex and final
    // iterations): a reopened phase gets what was left of it.
    if (state_.phase == at.phase) state_.phase_iteration = at.phase_iteration;
}

void CapacityOptimizer::step_initializing() {
    lloyd_iteration();
    ++state_.init_iterations;
    if (state_.init_iterations >= setup_.params.init_lloyd_iterations) start_weight_phase(Phase::Weights);
}

void CapacityOptimizer::start_weight_phase(Phase phase, bool keep_weights) {
    // Algorithm 1, line 6. After a Lloyd step the Voronoi cells of the moved
    // points are far nearer their targets than the cells of the old weights
    // (the points went to the barycenters of cells that held their shares),
    // so the final phase after the loop starts from zero too. Kept weights
    // are never used from a state where a cell is empty or blown up: the
    // damped Newton step cannot start from an empty cell, and may not get
    // back from a cell many times its target, while the Voronoi cells of
    // distinct points are neither.
    // (rpd_ always belongs to the current points and weights: when they are
    // zero already, as after the initial Lloyd steps, there is nothing to redo.)
    const bool zero = std::all_of(weights_.begin(), weights_.end(), [](double w) { return w == 0; });
    const bool blown_up = rpd_.empty_cells() > 0 || state_.capacity_max_rel_err > blow_up_error();
    if ((!keep_weights || blown_up) && !zero) {
        std::fill(weights_.begin(), weights_.end(), 0.0);
        update_diagram();
    }
    if (phase == Phase::Weights) state_.newton_per_weight_phase.push_back(0);
    state_.phase = phase;
    state_.phase_iteration = 0;
    stall_window_std_ = state_.capacity_rel_std;
    weight_halving_hint_ = state_.capacity_rel_std > kFarFromTargets ? 1 : 0;
    // KMT: the damped step keeps every cell at least half the smallest cell
    // (or target) of the phase's start, so no cell empties.
    double smallest_cell = *std::min_element(rpd_.capacity.begin(), rpd_.capacity.end());
    double smallest_target = *std::min_element(targets_.begin(), targets_.end());
    eps0_ = 0.5 * std::min(smallest_cell > 0 ? smallest_cell : smallest_target, smallest_target);
}

bool CapacityOptimizer::final_phase_stalled() {
    // KMT's damped Newton converges, but on thin parts (cells across a tube)
    // its damped stage can take tens of iterations: the phase is cut off by
    // lack of progress, not by a count that such meshes exceed.
    if (state_.phase_iteration % kStallWindow != 0) return false;
    const bool stalled = state_.phase_iteration > 0 && state_.capacity_rel_std > 0.99 * stall_window_std_;
    stall_window_std_ = state_.capacity_rel_std;
    return stalled;
}

bool CapacityOptimizer::at_tolerance() const {
    return state_.capacity_rel_std <= setup_.params.capacity_tolerance &&
           state_.capacity_max_rel_err <= setup_.params.capacity_max_tolerance && state_.empty_cells == 0;
}

void CapacityOptimizer::step_weights() {
    const bool final_phase = state_.phase == Phase::FinalWeights;
    bool reached = state_.weight_gradient_norm <= state_.delta_w && (!final_phase || at_tolerance());
    if (!reached) {
        if (!newton_iteration()) {
            weights_stuck();
            return;
        }
        ++state_.phase_iteration;
        if (final_phase) ++state_.final_weight_iterations;
        else ++state_.weight_iterations, ++state_.newton_per_weight_phase.back();
        reached = state_.weight_gradient_norm <= state_.delta_w && (!final_phase || at_tolerance());
    }
    if (final_phase) {
        if (reached && setup_.params.noise_sigma > 0 && state_.randomize_rounds == 0) {
            state_.phase = Phase::Randomizing;  // Algorithm 1, line 12; then the final weights again
        } else if (reached) {
            state_.converged = true;
            state_.phase = Phase::Done;
        } else if (state_.phase_iteration >= setup_.params.max_final_weight_iterations) {
            finish_short("the final weight phase reached no tolerance in " + std::to_string(state_.phase_iteration) +
                         " Newton iterations");
        } else if (final_phase_stalled()) {
            finish_short("the final weight phase stalled (less than 1% gained in " + std::to_string(kStallWindow) +
                         " Newton iterations)");
        }
        return;
    }
    if (reached || state_.phase_iteration >= setup_.params.max_weight_iterations) {
        state_.phase = Phase::Vertices;
        state_.phase_iteration = 0;
        lbfgs_.clear();
    }
}

void CapacityOptimizer::step_vertices() {
    // The phase ends at the start of the next step, so that the state after
    // each vertex iteration shows that iteration (the next weight phase
    // resets the weights).
    const OptimizerParams& p = setup_.params;
    // After the randomness improvement one short round, so that the points
    // relax without settling back into hexagons.
    const bool after_noise = state_.randomize_rounds > 0;
    const int max_iterations = after_noise ? p.noise_vertex_iterations : p.max_vertex_iterations;
    const bool reached = state_.position_gradient_norm <= state_.delta_x;
    const bool drifted = state_.phase_iteration > 0 && state_.capacity_rel_std > p.max_vertex_drift;
    if (reached || drifted || state_.phase_iteration >= max_iterations) {
        ++state_.outer_iteration;
        // Algorithm 1, line 10: the loop ends once the vertex threshold holds.
        const bool loop_done = reached || state_.outer_iteration >= (after_noise ? 1 : p.max_outer_iterations);
        const bool moved = state_.phase_iteration > 0;
        start_weight_phase(loop_done ? Phase::FinalWeights : Phase::Weights, !moved);
        step_weights();
        return;
    }
    if (p.vertex_step == VertexStep::Lloyd) lloyd_iteration();
    else lbfgs_iteration();
    ++state_.vertex_iterations;
    ++state_.phase_iteration;
}

void CapacityOptimizer::remember_if_best() {
    if (state_.empty_cells > 0 || !(state_.capacity_rel_std < best_.capacity_rel_std)) return;
    best_.points = points_;
    best_.point_triangle = point_triangle_;
    best_.weights = weights_;
    best_.capacity_rel_std = state_.capacity_rel_std;
    best_.step = state_.step;
}

void CapacityOptimizer::restore_best() {
    if (best_.points.empty()) return;
    points_ = best_.points;
    point_triangle_ = best_.point_triangle;
    weights_ = best_.weights;
    lbfgs_.clear();
    update_diagram();
    ++state_.recoveries.restored_best;
}

void CapacityOptimizer::finish_short(const std::string& why) {
    if (best_.points.empty()) {
        state_.phase = Phase::Failed;
        state_.message = why;
        return;
    }
    const bool restored = best_.capacity_rel_std < state_.capacity_rel_std || state_.empty_cells > 0;
    if (restored) restore_best();
    state_.phase = Phase::Done;
    state_.converged = at_tolerance();
    state_.message = why + "; " + (restored ? "kept the best state (step " + std::to_string(best_.step) + ")" : "kept the last state") +
                     ": relative capacity std " + scientific(state_.capacity_rel_std) + ", max " +
                     scientific(state_.capacity_max_rel_err);
}

RestrictedPowerDiagram CapacityOptimizer::diagram_of(const std::vector<Vec3>& x, const std::vector<double>& w) {
    if (setup_.abandon && setup_.abandon->load()) throw RunAbandoned();
    auto start_time = Clock::now();
    ++state_.rpd_evaluations;
    RpdOptions options;
    options.keep_geometry = setup_.keep_geometry || setup_.features;  // features need the pieces
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh_, x, w, options);
    state_.timings.rpd += seconds_since(start_time);
    return rpd;
}

void CapacityOptimizer::update_diagram() {
    rpd_ = diagram_of(points_, weights_);
    update_measures();
}

void CapacityOptimizer::update_measures() {
    const CapacityStatistics stats = capacity_statistics(rpd_.capacity, targets_);
    state_.capacity_rel_std = stats.relative_std;
    state_.capacity_max_rel_err = stats.max_relative_error;
    // |m^c - m| = rel std * mean target * sqrt(n)
    state_.weight_gradient_norm = stats.relative_std * stats.total / std::sqrt(static_cast<double>(setup_.n));
    state_.position_gradient_norm = tangent_gradient().norm();
    state_.functional = functional(rpd_, weights_);
    state_.empty_cells = rpd_.empty_cells();
}

void CapacityOptimizer::record_history() {
    remember_if_best();
    state_.history.push_back({state_.step, state_.phase, state_.functional, state_.weight_gradient_norm,
                              state_.position_gradient_norm, state_.capacity_rel_std, state_.capacity_max_rel_err});
}

}  // namespace ccbn
