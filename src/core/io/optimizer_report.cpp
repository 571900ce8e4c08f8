#include "io/optimizer_report.h"

#include "io/analysis_report.h"

namespace ccbn {
namespace {

/// The valence shares before the randomness improvement (the final ones are
/// in the analysis), or null when it did not run.
nlohmann::json randomness_report(const OptimizerState& s) {
    if (s.randomize_rounds == 0) return nullptr;
    return {{"perturbed_points", s.noise_perturbed_points},
            {"valence_shares_before", valence_shares_json(valence_histogram(s.valence_before_noise))}};
}

}  // namespace

nlohmann::json optimizer_report(const OptimizerState& s, const OptimizerParams& p, int n, const std::string& mesh_path,
                                std::uint64_t seed, double wall_seconds) {
    nlohmann::json history = nlohmann::json::array();
    for (const HistoryRow& row : s.history)
        history.push_back({{"step", row.step},
                           {"phase", to_string(row.phase)},
                           {"F", row.functional},
                           {"weight_gradient_norm", row.weight_gradient_norm},
                           {"position_gradient_norm", row.position_gradient_norm},
                           {"capacity_rel_std", row.capacity_rel_std},
                           {"capacity_max_rel_err", row.capacity_max_rel_err}});
    return {
        {"mesh", mesh_path},
        {"n", n},
        {"seed", seed},
        {"parameters",
         {{"alpha1", p.alpha1},
          {"theta1", p.theta1},
          {"alpha2", p.alpha2},
          {"theta2", p.theta2},
          {"max_weight_iterations", p.max_weight_iterations},
          {"max_vertex_iterations", p.max_vertex_iterations},
          {"max_final_weight_iterations", p.max_final_weight_iterations},
          {"max_step_halvings", p.max_step_halvings},
          {"init_lloyd_iterations", p.init_lloyd_iterations},
          {"capacity_tolerance", p.capacity_tolerance},
          {"capacity_max_tolerance", p.capacity_max_tolerance},
          {"vertex_step", to_string(p.vertex_step)},
          {"step_rule", to_string(p.step_rule)},
          {"solver", to_string(p.solver)},
          {"noise", p.noise_sigma},
          {"regularity_spread", p.regularity_spread},
          {"noise_vertex_iterations", p.noise_vertex_iterations}}},
        {"thresholds", {{"delta_w", s.delta_w}, {"delta_x", s.delta_x}}},
        {"converged", s.converged},
        {"message", s.message},
        {"capacity_rel_std", s.capacity_rel_std},
        {"capacity_max_rel_err", s.capacity_max_rel_err},
        {"empty_cells", s.empty_cells},
        {"F", s.functional},
        {"iterations",
         {{"steps", s.step},
          {"diagrams", s.rpd_evaluations},
          {"init_lloyd", s.init_iterations},
          {"outer", s.outer_iteration},
          {"weight", s.weight_iterations},
          {"vertex", s.vertex_iterations},
          {"final_weight", s.final_weight_iterations},
          {"newton_per_weight_phase", s.newton_per_weight_phase},
          {"line_search_halvings", s.line_search_halvings},
          {"factorizations", s.solves.factorizations},
          {"preconditioned_solves", s.solves.preconditioned_solves},
          {"single_precision_factors", s.solves.single_precision_factors},
          {"two_domain_factors", s.solves.two_domain_factors},
          {"cg_iterations", s.solves.cg_iterations},
          {"factor_entries", s.solves.factor_entries},
          {"factor_flops", s.solves.factor_flops},
          {"bridges", s.bridges}}},
        {"timings",
         {{"rpd", s.timings.rpd},
          {"linear_solve", s.timings.linear_solve},
          {"solve_analysis", s.solves.analysis_seconds},
          {"solve_factorization", s.solves.factorization_seconds},
          {"solve_cg", s.solves.cg_seconds},
          {"projection", s.timings.projection},
          {"other", s.timings.other},
          {"total", wall_seconds}}},
        {"recoveries",
         {{"gradient_steps", s.recoveries.gradient_steps},
          {"stuck_weight_phases", s.recoveries.stuck_weight_phases},
          {"restored_best", s.recoveries.restored_best}}},
        {"randomness", randomness_report(s)},
        {"history", history},
    };
}

}  // namespace ccbn
