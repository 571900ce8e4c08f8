#pragma once
// Algorithm 1 of the paper as a stepping object: each step() advances one
// initial Lloyd iteration, one Newton iteration of the weights or one vertex
// iteration, and the state can be read after it. Parameters may change
// between steps. The batch command and the viewer's thread drive this same
// object, so both run one code path.
//
// Not thread-safe: one thread owns it; others talk to that thread.
#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "features/feature_curves.h"
#include "optimize/lbfgs_memory.h"
#include "optimize/optimizer_params.h"
#include "optimize/optimizer_state.h"
#include "optimize/weight_system_solver.h"
#include "spatial/surface_projector.h"
#include "rpd/restricted_power_diagram.h"

namespace ccbn {

struct OptimizerSetup {
    int n = 1000;
    std::uint64_t seed = 1;
    OptimizerParams params;
    std::vector<double> target_ratio;  ///< theta_i per point (multi-capacity); empty: uniform
    std::vector<int> point_class;      ///< optional class per point: each class is initialized separately
    std::vector<Vec3> initial_points;  ///< optional: start here instead of random points
    /// Optional, with initial_points: their weights, a warm start that goes
    /// straight to the weight phase (no initial Lloyd iterations), as after
    /// the density changes under points that are already well spread.
    std::vector<double> initial_weights;
    /// Optional, one flag per point: pinned points stay where they are in
    /// every vertex phase (their weights still bring their cells to their
    /// capacities). With random initial points they pin where they start.
    std::vector<char> pinned;
    /// Optional, with initial_weights: the phase of Algorithm 1 the run goes on
    /// in (a reopened session); without it a warm start begins a weight phase.
    std::optional<RunProgress> resume;
    bool keep_geometry = false;        ///< keep cell polygons in diagram() (for drawing)
    /// Sharp feature curves the points whose cells they cut move onto; none if null.
    std::shared_ptr<const FeatureCurves> features;
    /// Optional: once it reads true, the next diagram throws RunAbandoned
    /// instead, so that a run nobody will read (its window closed) ends
    /// within a diagram rather than at the end of a step, which takes tens
    /// of seconds at a million points. The optimizer is unusable after it.
    const std::atomic<bool>* abandon = nullptr;
};

/// Thrown out of a step when OptimizerSetup::abandon is set.
struct RunAbandoned : std::exception {
    const char* what() const noexcept override { return "the run was abandoned"; }
};

/// The most points any run takes, whatever the mesh (front ends check their
/// options against it before they read anything).
inline constexpr int kMaxPointCount = 20'000'000;

/// Why a point count as typed (an option's value, a Python int's digits) is
/// refused before it is converted to an int: not a whole number, below 1, or
/// more than kMaxPointCount, however many digits it has; empty if it is none
/// of these. A leading '+' is accepted.
std::string point_count_text_problem(std::string_view text);

/// \throw InputError("-n", ...) for n < 1, more points than the mesh can hold
/// sensibly, or points closer together than its coordinates can tell apart.
void validate_point_count(const SurfaceMesh& mesh, int n);

class CapacityOptimizer {
public:
    /// \throw InputError for n < 1, n too large for the mesh, or bad parameters.
    CapacityOptimizer(std::shared_ptr<const SurfaceMesh> mesh, OptimizerSetup setup);
    /// Copies the mesh (the optimizer may outlive the caller's).
    CapacityOptimizer(const SurfaceMesh& mesh, OptimizerSetup setup)
        : CapacityOptimizer(std::make_shared<const SurfaceMesh>(mesh), std::move(setup)) {}

    /// Advances one iteration; returns false once the run is Done or Failed.
    bool step();
    bool finished() const { return state_.phase == Phase::Done || state_.phase == Phase::Failed; }

    /// One Newton iteration of the weights, or one vertex iteration, outside
    /// the schedule of Algorithm 1 (the viewer's "step" buttons); the phase
    /// is left as it is.
    void manual_weight_step();
    void manual_vertex_step();

    /// Ends the run now with the best state it reached (the smallest
    /// capacity error with no empty cell); `why` becomes the state's message.
    void stop(const std::string& why);

    /// Takes effect at the next step. \throw InputError for bad values.
    void set_params(const OptimizerParams& params);
    const OptimizerParams& params() const { return setup_.params; }
    /// Starts over from new random points (same mesh, parameters).
    void reset(std::uint64_t seed);

    const OptimizerState& state() const { return state_; }
    const std::vector<Vec3>& points() const { return points_; }
    /// The mesh triangle each point lies on.
    const std::vector<int>& point_triangles() const { return point_triangle_; }
    const std::vector<double>& weights() const { return weights_; }
    const std::vector<double>& targets() const { return targets_; }
    const std::vector<int>& point_class() const { return setup_.point_class; }
    /// One flag per point, or empty for none pinned.
    const std::vector<char>& pinned() const { return setup_.pinned; }
    /// Takes effect at the next vertex step. \throw InputError unless empty or one flag per point.
    void set_pinned(std::vector<char> pinned);
    /// Per point: 1 if it sits on a feature curve (features only).
    const std::vector<char>& on_feature() const { return on_feature_; }
    const RestrictedPowerDiagram& diagram() const { return rpd_; }
    const SurfaceMesh& mesh() const { return *mesh_ptr_; }

private:
    void start();
    /// A warm start that goes on where a saved run stood.
    void resume(const RunProgress& at);
    std::vector<SurfacePoint> initial_points() const;
    /// Built on first use: a weights-only run never projects a point.
    const SurfaceProjector& projector();
    /// A weight phase, the final one too, starts from zero weights (Algorithm 1,
    /// line 6) unless `keep_weights`: the weights belong to the points as they
    /// stand (a warm start, a resumed run, the best state taken up again, a
    /// vertex phase that moved no point). Even then a blown-up state starts from zero.
    void start_weight_phase(Phase phase, bool keep_weights = false);
    void step_initializing();
    void step_weights();
    void step_vertices();
    void finish_weight_iteration();
    void finish_vertex_iteration();

    // weight_phase.cpp
    /// One damped Newton iteration, or a scaled gradient step where the
    /// Newton direction finds no acceptable step; false if neither does.
    bool newton_iteration();
    /// Moves the weights along tau * dw for the first tau = 1, 1/2, ... that
    /// `rule` accepts (and no cell falls below eps0_); false if none does.
    /// A Newton direction's trials are shaped by newton_trial_weights.
    bool weight_line_search(const Eigen::VectorXd& dw, bool newton, StepRule rule, int max_halvings);
    bool bridge_separated_cells(const std::vector<int>& piece_of_site, int pieces);
    /// A weight phase that cannot step: back to the best state and on to the
    /// final weights, or (in the final phase) the end of the run.
    void weights_stuck();
    // randomness_phase.cpp
    void randomize_regular_points();
    // vertex_phase.cpp
    void lloyd_iteration();
    /// The relative error of a blown-up cell: 9 (10 times its target) with
    /// the default drift bound, 180 times max_vertex_drift in general.
    /// A weight phase that would keep its weights (a warm start, a resumed
    /// run, a vertex phase that moved nothing) starts from zero instead from
    /// such a state, which the damped Newton step may not get back from.
    double blow_up_error() const;
    /// An L-BFGS step in a vertex phase may not blow a cell up, or double
    /// the largest error beyond that. (Lloyd steps go the whole way; for
    /// L-BFGS dropping the check left the camel's points closer together:
    /// 2000 points, seeds 1-2, min spacing 0.25 -> 0.15 and 0.35 -> 0.27.)
    bool capacities_acceptable(const RestrictedPowerDiagram& rpd, double max_error_before) const;
    void lbfgs_iteration();
    Eigen::VectorXd tangent_gradient() const;
    /// F(X, W) from a diagram of X with weights w.
    double functional(const RestrictedPowerDiagram& rpd, const std::vector<double>& w) const;
    void move_points(const std::vector<Vec3>& proposed);
    /// Replaces the feature points' positions in `proposed` by their places on the curves.
    void snap_to_features(std::vector<Vec3>& proposed);

    void update_diagram();
    RestrictedPowerDiagram diagram_of(const std::vector<Vec3>& x, const std::vector<double>& w);
    void update_measures();
    void record_history();
    bool at_tolerance() const;
    /// Checked every kStallWindow iterations of the final phase.
    bool final_phase_stalled();
    /// The best state so far: the smallest capacity error, no empty cell.
    void remember_if_best();
    void restore_best();
    /// Ends the run with the best state and `why` (Failed only if there is none).
    void finish_short(const std::string& why);


    std::shared_ptr<const SurfaceMesh> mesh_ptr_;
    const SurfaceMesh& mesh_;  ///< *mesh_ptr_
    OptimizerSetup setup_;
    std::unique_ptr<SurfaceProjector> projector_;
    double total_mass_ = 0;
    double mean_cell_area_ = 0;
    std::vector<Vec3> points_;
    std::vector<int> point_triangle_;
    std::vector<double> weights_;
    std::vector<double> targets_;
    RestrictedPowerDiagram rpd_;
    double eps0_ = 0;  ///< KMT: the smallest cell the damped Newton step may leave
    LbfgsMemory lbfgs_;
    WeightSystemSolver weight_solver_;  ///< keeps a factor from one Newton system to the next
    std::vector<char> on_feature_;
    int weight_halving_hint_ = 0;  ///< where the next weight line search starts, in halvings
    static constexpr int kStallWindow = 10;
    double stall_window_std_ = INFINITY;  ///< capacity rel std at the start of the stall window
    struct BestState {
        std::vector<Vec3> points;
        std::vector<int> point_triangle;
        std::vector<double> weights;
        double capacity_rel_std = INFINITY;
        int step = 0;
    } best_;
    OptimizerState state_;
};

}  // namespace ccbn
