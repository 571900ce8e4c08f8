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
    NodeNumbering numbering;
    Eigen::Index size = 0;

    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
        const Eigen::VectorXd renumbered = numbering.to_new(r);
        Eigen::VectorXd solution;
        if (single) single->solve(renumbered, solution);
        else solution = cholesky->solve(renumbered);
        z = numbering.to_old(solution);
    }
};

WeightSystemSolver::WeightSystemSolver(LinearSolver kind, int reuse_from_sites)
    : kind_(kind), reuse_from_sites_(reuse_from_sites) {}
WeightSystemSolver::~WeightSystemSolver() = default;
WeightSystemSolver::WeightSystemSolver(WeightSystemSolver&&) noexcept = default;
WeightSystemSolver& WeightSystemSolver::operator=(WeightSystemSolver&&) noexcept = default;

Eigen::VectorXd WeightSystemSolver::solve(const SparseMatrix& L, const Eigen::VectorXd& b, double relative_residual) {
    if (kind_ == LinearSolver::ConjugateGradient) return iterative_solve(L, b);
    const bool reuse = L.rows() >= reuse_from_sites_ && factor_ && factor_->size == L.rows() && !factor_stale_;
    if (reuse) {
        Eigen::VectorXd x;
        int iterations = 0;
        const auto start = Clock::now();
        const bool converged = preconditioned_cg(L, b, relative_residual, x, iterations);
        ++stats_.preconditioned_solves;
        stats_.cg_iterations += iterations;
        stats_.cg_seconds += seconds_since(start);
        factor_stale_ = iterations > kIterationsBeforeRefactor;
        if (converged) return x;
    }
    return factorize_and_solve(L, b);
}

Eigen::VectorXd WeightSystemSolver::factorize_and_solve(const SparseMatrix& L, const Eigen::VectorXd& b) {
    // CHOLMOD's automatic choice, with two settings measured on the bunny
    // (2 threads): AMD alone, because its default also tries METIS when AMD
    // fills much, which cost 500 ms of analysis at 100K sites for a 20%
    // smaller factor (at 1M: 8 s of METIS analysis against 2.5 s, for a
    // factorization 15% faster); and the supernodal method only from 150
    // flops per factor entry up (CHOLMOD: 40). At 10K sites, 78 flops per
    // entry, the simplicial factorization took 9 ms against 26-33 ms
    // supernodal; at 100K, 261 per entry, supernodal is faster.
    factor_ = std::make_unique<Factor>();
    Cholesky& cholesky = *factor_->cholesky;
    cholesky.setMode(Eigen::CholmodAuto);
    cholesky.cholmod().nmethods = 1;
    cholesky.cholmod().method[0].ordering = CHOLMOD_AMD;
    cholesky.cholmod().supernodal_switch = 150;
    auto start = Clock::now();
    factor_->numbering = breadth_first_numbering(L);
    const SparseMatrix lower = renumbered_lower_triangle(L, factor_->numbering);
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
    factor_->size = L.rows();
    factor_stale_ = false;
    Eigen::VectorXd x = factor_->numbering.to_old(cholesky.solve(factor_->numbering.to_new(b)));
    factor_->single = SinglePrecisionFactor::copy_of(*cholesky.factor());
    if (factor_->single) {
        factor_->cholesky.reset();  // half its memory is enough from now on
        ++stats_.single_precision_factors;
    }
    stats_.factorization_seconds += seconds_since(start);
    return x;
}

bool WeightSystemSolver::preconditioned_cg(const SparseMatrix& L, const Eigen::VectorXd& b, double relative_residual,
                                           Eigen::VectorXd& x, int& iterations) const {
    const double goal = relative_residual * b.norm();
    x = Eigen::VectorXd::Zero(b.size());
    Eigen::VectorXd r = b;
    Eigen::VectorXd z;
    factor_->apply(r, z);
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
        factor_->apply(r, z);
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
