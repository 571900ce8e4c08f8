#pragma once
// The tunable parameters of Algorithm 1 (paper Section 4, NOTES.md), all with
// the paper's defaults. They may change between two steps of a run.
#include <string>

namespace ccbn {

enum class VertexStep { Lloyd, Lbfgs };
enum class StepRule { DampedNewton, Armijo };  ///< Kitagawa-Merigot-Thibert, or the paper's Armijo
enum class LinearSolver { Cholesky, ConjugateGradient };

struct OptimizerParams {
    double alpha1 = 0.1, theta1 = 1.0;  ///< delta_w = alpha1 / n * m_gamma^theta1
    double alpha2 = 0.1, theta2 = 1.2;  ///< delta_x = alpha2 / n * m_gamma^theta2
    int max_weight_iterations = 10;     ///< per weight phase of the loop
    int max_vertex_iterations = 20;     ///< per vertex phase
    /// The final phase runs until the tolerance while it makes progress: it
    /// stops short once 10 iterations gain less than 1% (a stall), or here.
    int max_final_weight_iterations = 200;
    int max_outer_iterations = 8;       ///< weight + vertex rounds before giving up on delta_x
    /// A weight step is halved at most this often (each halving costs a
    /// diagram) before the phase counts as stuck and recovers.
    int max_step_halvings = 31;
    /// A vertex phase moves points with the weights fixed, which lets the
    /// capacities drift; it also ends once their relative std exceeds this.
    double max_vertex_drift = 0.05;
    int init_lloyd_iterations = 3;      ///< the paper's 3-5
    double capacity_tolerance = 1e-6;   ///< relative capacity std the final weight phase reaches
    double capacity_max_tolerance = 1e-6;  ///< ... and the largest relative error of a single cell (the promise)
    VertexStep vertex_step = VertexStep::Lloyd;
    StepRule step_rule = StepRule::DampedNewton;
    LinearSolver solver = LinearSolver::Cholesky;
    /// Randomness improvement (Section 4.4): Gaussian noise of this many mean
    /// neighbour distances on regular points and their one-ring; 0 turns it off.
    double noise_sigma = 0.3;
    /// A point is regular when it has 6 neighbours whose distances vary by at
    /// most this (std / mean).
    double regularity_spread = 0.1;
    /// Vertex iterations of the one weight + vertex round after the noise.
    int noise_vertex_iterations = 1;
};

/// \throw InputError("--name", reason) for a negative, non-finite or out of range value.
void validate(const OptimizerParams& params);

const char* to_string(VertexStep step);
const char* to_string(StepRule rule);
const char* to_string(LinearSolver solver);

}  // namespace ccbn
