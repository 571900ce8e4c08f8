#include "optimize/weight_system_solver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <cmath>

#include "optimize/breadth_first_numbering.h"
#include "optimize/single_precision_factor.h"
#include "util/errors.h"
#include "util/stopwatch.h"

namespace ccbn {

using SparseMatrix = Eigen::SparseMatrix<double>;

namespace {

/// Eigen's CHOLMOD wrapper with its factor in sight, to copy it.
class Cholesky : public Eigen::CholmodDecomposition<SparseMatrix> {
public:
    const cholmod_factor* factor() const { return m_cholmodFactor; }
};

}  // namespace

// The factor of the last L factorized, with its nodes renumbered breadth
// first (breadth_first_numbering.h): CHOLMOD's, or once its first solve is
// done, its copy in single precision when it is supernodal (large L).
struct WeightSystemSolver::Factor {
    std::unique_ptr<Cholesky> cholesky = std::make_unique<Cholesky>();
    std::optional<SinglePrecisionFactor> single;
    NodeNumbering numbering;  ///< of the sites
    Eigen::Index size = 0;

    /// z = A^-1 r, r and z in the factor's numbering.
    void solve(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
        if (single) single->solve(r, z);
        else z = cholesky->solve(r);
    }
    /// The same, r and z in the sites' order or in the factor's numbering.
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z, bool in_factor_numbering) const {
        if (in_factor_numbering) return solve(r, z);
        Eigen::VectorXd renumbered;
        solve(numbering.to_new(r), renumbered);
        z = numbering.to_old(renumbered);
    }
};

WeightSystemSolver::WeightSystemSolver(LinearSolver kind, int reuse_from_sites)
    : kind_(kind), reuse_from_sites_(reuse_from_sites) {}
WeightSystemSolver::~WeightSystemSolver() = default;
WeightSystemSolver::WeightSystemSolver(WeightSystemSolver&&) noexcept = default;
WeightSystemSolver& WeightSystemSolver::operator=(WeightSystemSolver&&) noexcept = default;

// Only where CG may use the factor: below that size every system is
// factorized afresh from the sites' order, so that the factor, and the
// answer, do not depend on which systems came before (a resumed run is
// the run it resumes).
const NodeNumbering* WeightSystemSolver::numbering_for(Eigen::Index sites) const {
    const bool reusable = factor_ && factor_->size == sites && sites >= reuse_from_sites_;
    return reusable ? &factor_->numbering : nullptr;
}

Eigen::VectorXd WeightSystemSolver::solve(const SparseMatrix& L, const Eigen::VectorXd& b, double relative_residual,
                                          const NodeNumbering* numbering) {
    if (kind_ == LinearSolver::ConjugateGradient)
        return numbering ? numbering->to_old(iterative_solve(L, numbering->to_new(b))) : iterative_solve(L, b);
    const bool in_factor_numbering = factor_ && numbering == &factor_->numbering;
    const bool reuse = L.rows() >= reuse_from_sites_ && factor_ && factor_->size == L.rows() && !factor_stale_ &&
                       (in_factor_numbering || !numbering);
    if (reuse) {
        Eigen::VectorXd x;
        int iterations = 0;
        const auto start = Clock::now();
        const bool converged = preconditioned_cg(L, numbering ? numbering->to_new(b) : b, relative_residual,
                                                 in_factor_numbering, x, iterations);
        ++stats_.preconditioned_solves;
        stats_.cg_iterations += iterations;
        stats_.cg_seconds += seconds_since(start);
        factor_stale_ = iterations > kIterationsBeforeRefactor;
        if (converged) return numbering ? numbering->to_old(x) : x;
    }
    return factorize_and_solve(L, b, numbering);
}

Eigen::VectorXd WeightSystemSolver::factorize_and_solve(const SparseMatrix& L, const Eigen::VectorXd& b,
                                                        const NodeNumbering* numbering) {
    // CHOLMOD's automatic choice, with two settings measured on the bunny
    // (2 threads): AMD alone, because its default also tries METIS when AMD
    // fills much, which cost 500 ms of analysis at 100K sites for a 20%
    // smaller factor (at 1M: 8 s of METIS analysis against 2.5 s, for a
    // factorization 15% faster); and the supernodal method only from 150
    // flops per factor entry up (CHOLMOD: 40). At 10K sites, 78 flops per
    // entry, the simplicial factorization took 9 ms against 26-33 ms
    // supernodal; at 100K, 261 per entry, supernodal is faster.
    // `numbering` may be the old factor's: it is read before that goes, and
    // the old factor goes before the new one is made, so that at a million
    // sites their 0.2-0.4 GB are not both held at the peak.
    auto factor = std::make_unique<Factor>();
    Cholesky& cholesky = *factor->cholesky;
    cholesky.setMode(Eigen::CholmodAuto);
    cholesky.cholmod().nmethods = 1;
    cholesky.cholmod().method[0].ordering = CHOLMOD_AMD;
    cholesky.cholmod().supernodal_switch = 150;
    auto start = Clock::now();
    const NodeNumbering breadth_first = breadth_first_numbering(L);
    const SparseMatrix lower = renumbered_lower_triangle(L, breadth_first);
    factor->numbering = numbering ? composed(*numbering, breadth_first) : breadth_first;
    factor_.reset();
    cholesky.analyzePattern(lower);
    stats_.analysis_seconds += seconds_since(start);
    stats_.factor_entries += cholesky.cholmod().lnz;
    stats_.factor_flops += cholesky.cholmod().fl;
    start = Clock::now();
    cholesky.factorize(lower);
    ++stats_.factorizations;
    if (cholesky.info() != Eigen::Success) {
        factor_.reset();
        throw SolverError("the weight Hessian could not be factorized");
    }
    factor->size = L.rows();
    factor_stale_ = false;
    Eigen::VectorXd x = factor->numbering.to_old(cholesky.solve(factor->numbering.to_new(b)));
    factor->single = SinglePrecisionFactor::copy_of(*cholesky.factor());
    if (factor->single) {
        factor->cholesky.reset();  // half its memory is enough from now on
        ++stats_.single_precision_factors;
    }
    factor_ = std::move(factor);
    stats_.factorization_seconds += seconds_since(start);
    return x;
}

bool WeightSystemSolver::preconditioned_cg(const SparseMatrix& L, const Eigen::VectorXd& b, double relative_residual,
                                           bool in_factor_numbering, Eigen::VectorXd& x, int& iterations) const {
    const double goal = relative_residual * b.norm();
    x = Eigen::VectorXd::Zero(b.size());
    Eigen::VectorXd r = b;
    Eigen::VectorXd z;
    factor_->apply(r, z, in_factor_numbering);
    Eigen::VectorXd p = z, q;
    double rz = r.dot(z);
    for (iterations = 0; iterations < 2 * kIterationsBeforeRefactor; ++iterations) {
        if (r.norm() <= goal) return true;
        q = L * p;
        const double curvature = p.dot(q);
        if (!(curvature > 0)) return false;  // not definite in floating point: factorize afresh
        const double alpha = rz / curvature;
        x += alpha * p;
        r -= alpha * q;
        factor_->apply(r, z, in_factor_numbering);
        const double rz_next = r.dot(z);
        p = z + (rz_next / rz) * p;
        rz = rz_next;
    }
    return r.norm() <= goal;
}

Eigen::VectorXd WeightSystemSolver::iterative_solve(const SparseMatrix& L, const Eigen::VectorXd& b) const {
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg(L);
    cg.setTolerance(1e-12);
    cg.setMaxIterations(5000);
    Eigen::VectorXd x = cg.solve(b);
    if (cg.info() != Eigen::Success && cg.error() > 1e-6)
        throw SolverError("conjugate gradients did not converge on the weight Hessian");
    return x;
}

}  // namespace ccbn
