#pragma once
// The linear systems of the weight phase, L dw = b with L a shifted graph
// Laplacian of the diagram (newton_direction.h). Each Newton iteration
// brings a new L, but one close to the last: the points do not move within
// a weight phase and the weights change little after the first steps. At a
// million sites a Cholesky factorization costs 5-8 s and a solve with it
// 0.15 s, so from `reuse_from_sites` sites on, the factor of an earlier L
// preconditions conjugate gradients on the new one (in single precision
// when it is supernodal: single_precision_factor.h), and L is factorized
// again only when that takes too many iterations. A factor is made with its
// nodes renumbered breadth first (breadth_first_numbering.h), and the
// systems it then preconditions are best built in that numbering. From
// `two_domains_from_sites` sites on, L is factorized in two halves at once
// (two_domain_factor.h), one on each core, and in single precision from the
// start: CG on the new factor solves the first system too.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <optional>

#include "optimize/optimizer_params.h"
#include "optimize/weight_solver_stats.h"

namespace ccbn {

struct NodeNumbering;

class WeightSystemSolver {
public:
    /// More iterations than this mean the factor is too far from L: the next
    /// system is factorized afresh. A solve that has not converged by twice
    /// this many is redone with a new factor. (A factorization costs about
    /// 50 solves with a factor at 1M sites, 30 at 100K.)
    static constexpr int kIterationsBeforeRefactor = 15;

    /// The largest separator a two-domain factorization may have.
    static constexpr int kLargestSeparator = 4000;

    /// From `two_domains_from_sites` sites on, a system is factorized in two
    /// halves at once (two_domain_factor.h).
    explicit WeightSystemSolver(LinearSolver kind = LinearSolver::Cholesky, int reuse_from_sites = 50000,
                                int two_domains_from_sites = 100000);
    ~WeightSystemSolver();
    WeightSystemSolver(WeightSystemSolver&&) noexcept;
    WeightSystemSolver& operator=(WeightSystemSolver&&) noexcept;

    /// x with |L x - b| <= relative_residual |b| (exact up to rounding when
    /// L is factorized afresh whole), where L's nodes are the sites renumbered by
    /// `numbering` (nullptr: in their own order); b and x are in the sites'
    /// order.
    /// \throw SolverError if L cannot be factorized (or CG diverges).
    Eigen::VectorXd solve(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& b, double relative_residual,
                          const NodeNumbering* numbering = nullptr);
    /// The numbering to build the next system of `sites` unknowns in: the
    /// current factor's if CG may reuse it (from `reuse_from_sites` on),
    /// else nullptr. Valid until the next solve.
    const NodeNumbering* numbering_for(Eigen::Index sites) const;
    const WeightSolverStats& stats() const { return stats_; }
    LinearSolver kind() const { return kind_; }

private:
    struct Factor;
    Eigen::VectorXd factorize_and_solve(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& b,
                                        const NodeNumbering* numbering);
    /// The same with a two-domain factor, and CG on it to the residual asked:
    /// nothing (and the old factor kept) if L does not split, and L
    /// factorized whole if a half cannot be factorized or CG fails.
    std::optional<Eigen::VectorXd> factorize_in_two_domains_and_solve(const Eigen::SparseMatrix<double>& L,
                                                                      const Eigen::VectorXd& b,
                                                                      double relative_residual,
                                                                      const NodeNumbering* numbering);
    /// False if CG has not converged within the iteration limit. L, b and x
    /// in the factor's numbering if `in_factor_numbering`, else the sites'.
    bool preconditioned_cg(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& b, double relative_residual,
                           bool in_factor_numbering, Eigen::VectorXd& x, int& iterations) const;
    Eigen::VectorXd iterative_solve(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& b) const;

    LinearSolver kind_;
    int reuse_from_sites_;
    int two_domains_from_sites_;
    std::unique_ptr<Factor> factor_;
    bool factor_stale_ = false;
    WeightSolverStats stats_;
};

}  // namespace ccbn
