#include "optimize/weight_system_solver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <cmath>

#include "optimize/breadth_first_numbering.h"
#include "optimize/level_set_split.h"
#include "optimize/single_precision_factor.h"
#include "optimize/two_domain_factor.h"
#include "util/errors.h"
#include "util/symmetric_product.h"
#include "util/stopwatch.h"

namespace ccbn {

using SparseMatrix = Eigen::SparseMatrix<double>;

namespace {

/// Eigen's CHOLMOD wrapper with its factor in sight, to copy it.
class Cholesky : public Eigen::CholmodDecomposition<SparseMatrix> {
public:
    const cholmod_factor* factor() const { return m_cholmodFactor; }
};

/// Conjugate gradients from x = 0 on the system `product` (p -> L p),
/// preconditioned by `precondition` (r, z -> z = M^-1 r). False if they have
/// not converged within `max_iterations`, or L is not definite along the way.
template <class Product, class Precondition>
bool conjugate_gradients(const Product& product, const Precondition& precondition, const Eigen::VectorXd& b,
                         double relative_residual, int max_iterations, Eigen::VectorXd& x, int& iterations) {
    const double goal = relative_residual * b.norm();
    x = Eigen::VectorXd::Zero(b.size());
    Eigen::VectorXd r = b;
    Eigen::VectorXd z;
    precondition(r, z);
    Eigen::VectorXd p = z, q;
    double rz = r.dot(z);
    for (iterations = 0; iterations < max_iterations; ++iterations) {
        if (r.norm() <= goal) return true;
        q = product(p);
        const double curvature = p.dot(q);
        if (!(curvature > 0)) return false;  // not definite in floating point: factorize afresh
        const double alpha = rz / curvature;
        x += alpha * p;
        r -= alpha * q;
        precondition(r, z);
        const double rz_next = r.dot(z);
        p = z + (rz_next / rz) * p;
        rz = rz_next;
    }
    return r.norm() <= goal;
}

}  // namespace

// The factor of the last L factorized: CHOLMOD's, with its nodes renumbered
// breadth first (breadth_first_numbering.h), or once its first solve is
// done its copy in single precision when it is supernodal (large L); or, for
// the largest L, a two-domain factor with its nodes renumbered by halves
// (level_set_split.h).
struct WeightSystemSolver::Factor {
    std::unique_ptr<Cholesky> cholesky = std::make_unique<Cholesky>();
    std::optional<SinglePrecisionFactor> single;
    std::optional<TwoDomainFactor> two_domains;
    NodeNumbering numbering;  ///< of the sites
    Eigen::Index size = 0;

    /// z = A^-1 r, r and z in the factor's numbering.
    void solve(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
        if (two_domains) two_domains->solve(r, z);
        else if (single) single->solve(r, z);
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

WeightSystemSolver::WeightSystemSolver(LinearSolver kind, int reuse_from_sites, int two_domains_from_sites)
    : kind_(kind), reuse_from_sites_(reuse_from_sites), two_domains_from_sites_(two_domains_from_sites) {}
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
    if (L.rows() >= two_domains_from_sites_)
        if (std::optional<Eigen::VectorXd> x = factorize_in_two_domains_and_solve(L, b, relative_residual, numbering))
            return *x;
    return factorize_and_solve(L, b, numbering);
}

std::optional<Eigen::VectorXd> WeightSystemSolver::factorize_in_two_domains_and_solve(const SparseMatrix& L,
                                                                                      const Eigen::VectorXd& b,
                                                                                      double relative_residual,
                                                                                      const NodeNumbering* numbering) {
    auto start = Clock::now();
    const std::optional<LevelSetSplit> split = level_set_split(L, kLargestSeparator);
    if (!split) return std::nullopt;
    // `numbering` may be the old factor's, which goes before the new one is
    // made (as in factorize_and_solve): a copy serves if this one fails.
    const std::optional<NodeNumbering> incoming = numbering ? std::optional(*numbering) : std::nullopt;
    auto factor = std::make_unique<Factor>();
    factor->numbering = incoming ? composed(*incoming, split->numbering) : split->numbering;
    factor_.reset();
    auto whole = [&] { return factorize_and_solve(L, b, incoming ? &*incoming : nullptr); };

    TwoDomainFactor::Cost cost;
    std::optional<TwoDomainFactor> two_domains;
    {
        const SparseMatrix lower = renumbered_lower_triangle(L, split->numbering);
        stats_.analysis_seconds += seconds_since(start);
        start = Clock::now();
        two_domains = TwoDomainFactor::factorize(lower, split->first, split->second, cost);
        stats_.analysis_seconds += cost.analysis_seconds;
        stats_.factorization_seconds += seconds_since(start) - cost.analysis_seconds;
    }
    if (!two_domains) return whole();
    ++stats_.factorizations;
    ++stats_.single_precision_factors;
    ++stats_.two_domain_factors;
    stats_.factor_entries += cost.factor_entries;
    stats_.factor_flops += cost.factor_flops;
    factor->cholesky.reset();
    factor->two_domains = std::move(two_domains);
    factor->size = L.rows();

    // The factor is in single precision: CG on it reaches the residual asked,
    // on L as it comes (in `numbering`), the factor's numbering being
    // split->numbering of that.
    start = Clock::now();
    Eigen::VectorXd x;
    int iterations = 0;
    const bool converged = conjugate_gradients(
        [&](const Eigen::VectorXd& p) { return symmetric_product(L, p); },
        [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
            Eigen::VectorXd renumbered;
            factor->solve(split->numbering.to_new(r), renumbered);
            z = split->numbering.to_old(renumbered);
        },
        incoming ? incoming->to_new(b) : b, relative_residual, 2 * kIterationsBeforeRefactor, x, iterations);
    ++stats_.preconditioned_solves;
    stats_.cg_iterations += iterations;
    stats_.cg_seconds += seconds_since(start);
    if (!converged) return whole();
    factor_ = std::move(factor);
    factor_stale_ = false;
    return incoming ? incoming->to_old(x) : x;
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
    return conjugate_gradients([&](const Eigen::VectorXd& p) { return symmetric_product(L, p); },
                               [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
                                   factor_->apply(r, z, in_factor_numbering);
                               },
                               b, relative_residual, 2 * kIterationsBeforeRefactor, x, iterations);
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
