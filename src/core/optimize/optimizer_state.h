#pragma once
// What a run of the optimizer reports after every step: the phase, the
// counts, the functional and its gradients, the capacity error, timings and
// the convergence history (the paper's Fig. 6).
#include <optional>
#include <string>
#include <vector>

#include "optimize/weight_solver_stats.h"

namespace ccbn {

enum class Phase { Initializing, Weights, Vertices, FinalWeights, Randomizing, Done, Failed };
const char* to_string(Phase phase);
/// The inverse of to_string; nullopt for a name that is no phase.
std::optional<Phase> parse_phase(const std::string& name);

/// Where a run stood in Algorithm 1: what a saved session needs so that,
/// reopened with its points and weights, the run goes on from there rather
/// than from the first weight phase.
struct RunProgress {
    Phase phase = Phase::Weights;
    int phase_iteration = 0;   ///< iterations done in that phase
    int init_iterations = 0;   ///< initial Lloyd iterations done
    int outer_iteration = 0;   ///< weight + vertex rounds done
    int randomize_rounds = 0;  ///< 1 once the randomness improvement has run
};

struct HistoryRow {
    int step = 0;
    Phase phase = Phase::Initializing;
    double functional = 0;             ///< F(X, W)
    double weight_gradient_norm = 0;   ///< |m^c - m|
    double position_gradient_norm = 0; ///< |grad_X F|, tangent parts
    double capacity_rel_std = 0;
    double capacity_max_rel_err = 0;
};

struct OptimizerTimings {
    double rpd = 0;           ///< seconds in restricted power diagrams
    double linear_solve = 0;  ///< Newton systems
    double projection = 0;    ///< closest points on the surface
    double other = 0;
    double total() const { return rpd + linear_solve + projection + other; }
};

/// What the optimizer did to keep going where the plain algorithm would
/// have stopped or made things worse.
struct OptimizerRecoveries {
    int gradient_steps = 0;          ///< weight iterations that fell back to a scaled gradient step
    int stuck_weight_phases = 0;     ///< weight phases that could not step and went back to the best state
    int restored_best = 0;           ///< times the best state so far was taken up again
    int total() const {
        return gradient_steps + stuck_weight_phases + restored_best;
    }
};

struct OptimizerState {
    Phase phase = Phase::Initializing;
    int step = 0;
    int outer_iteration = 0;        ///< weight + vertex rounds of Algorithm 1
    int phase_iteration = 0;        ///< iterations in the current phase
    int init_iterations = 0;
    int weight_iterations = 0;      ///< Newton iterations of the loop's weight phases
    int vertex_iterations = 0;
    int final_weight_iterations = 0;
    int randomize_rounds = 0;
    int noise_perturbed_points = 0;         ///< points the randomness improvement moved
    int feature_points = 0;                 ///< points on feature curves (with --features)
    int corner_points = 0;                  ///< of which hold a corner
    std::vector<int> valence_before_noise;  ///< per point, just before the randomness improvement
    std::vector<int> newton_per_weight_phase;  ///< Newton iterations of each weight phase
    int line_search_halvings = 0;
    WeightSolverStats solves;
    int rpd_evaluations = 0;        ///< restricted power diagrams computed
    int bridges = 0;                ///< weight raises that reconnected separated cells
    OptimizerRecoveries recoveries;

    double functional = 0;
    double weight_gradient_norm = 0;
    double position_gradient_norm = 0;
    double capacity_rel_std = 0;
    double capacity_max_rel_err = 0;
    int empty_cells = 0;
    double delta_w = 0, delta_x = 0;  ///< the paper's thresholds for this mesh and n

    bool converged = false;   ///< the final weight phase reached the capacity tolerance
    /// Why the run stopped short, when it did; the points and weights are
    /// then the best state the run reached (the smallest capacity error).
    std::string message;
    OptimizerTimings timings;
    double last_step_seconds = 0;
    std::vector<HistoryRow> history;
};

/// Where the run described by `s` stands, to go on from there later.
inline RunProgress run_progress(const OptimizerState& s) {
    return {s.phase, s.phase_iteration, s.init_iterations, s.outer_iteration, s.randomize_rounds};
}

}  // namespace ccbn
