// The single-precision copy of a supernodal Cholesky factor against dense
// solves in double, and the weight solver's conjugate gradients
// preconditioned with it against the residual they promise.
#include <gtest/gtest.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "grid_laplacian.h"
#include "optimize/single_precision_factor.h"
#include "optimize/weight_system_solver.h"

namespace ccbn {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// Eigen's CHOLMOD wrappers with the factor in sight.
template <class Decomposition>
class Exposed : public Decomposition {
public:
    const cholmod_factor& factor() const { return *this->m_cholmodFactor; }
};

/// Nodes numbered at random, so that the ordering matters; a shift that
/// keeps the condition number near 1e4, so that single precision is enough.
SparseMatrix shuffled_grid_laplacian(int w, int h, std::uint64_t seed) {
    return test::grid_laplacian({w, h, 0.5, 2.0, 1e-3, true}, seed);
}

using test::random_vector;

TEST(SinglePrecisionFactor, SolvesLikeADenseSolveToSinglePrecision) {
    const SparseMatrix L = shuffled_grid_laplacian(40, 30, 1);
    Exposed<Eigen::CholmodSupernodalLLT<SparseMatrix>> cholesky;
    cholesky.compute(L);
    ASSERT_EQ(cholesky.info(), Eigen::Success);
    ASSERT_TRUE(cholesky.factor().is_super);
    ASSERT_GT(cholesky.factor().nsuper, 20u) << "enough supernodes, with rows below their own, to test";
    const std::optional<SinglePrecisionFactor> single = SinglePrecisionFactor::copy_of(cholesky.factor());
    ASSERT_TRUE(single);

    const Eigen::MatrixXd dense(L);
    const Eigen::LDLT<Eigen::MatrixXd> reference(dense);
    for (std::uint64_t seed : {2, 3}) {
        const Eigen::VectorXd b = random_vector(L.rows(), seed);
        Eigen::VectorXd z;
        single->solve(b, z);
        const Eigen::VectorXd x = reference.solve(b);
        // Floats round to 6e-8; the solve's error grows with the shifted
        // Laplacian's condition number (near 1e4 here), its residual less.
        EXPECT_LT((z - x).norm() / x.norm(), 1e-3);
        EXPECT_LT((L * z - b).norm() / b.norm(), 1e-4);
    }
}

TEST(SinglePrecisionFactor, CopiesOnlySupernodalFactors) {
    const SparseMatrix L = shuffled_grid_laplacian(10, 10, 4);
    Exposed<Eigen::CholmodSimplicialLLT<SparseMatrix>> simplicial;
    simplicial.compute(L);
    ASSERT_EQ(simplicial.info(), Eigen::Success);
    EXPECT_FALSE(SinglePrecisionFactor::copy_of(simplicial.factor()));
}

TEST(SinglePrecisionFactor, PreconditionedSolvesStillReachTheAskedResidual) {
    // Large enough for CHOLMOD to choose a supernodal factor, which the
    // solver then keeps in single precision only (factorized whole, not in
    // two domains: test_two_domain_factor.cpp).
    const SparseMatrix first = shuffled_grid_laplacian(320, 320, 5);
    WeightSystemSolver solver(LinearSolver::Cholesky, 0, std::numeric_limits<int>::max());
    const Eigen::VectorXd b0 = random_vector(first.rows(), 6);
    EXPECT_LE((first * solver.solve(first, b0, 1e-6) - b0).norm() / b0.norm(), 1e-10)
        << "the first solve is with the double factor";
    // The same graph with every edge weight scaled by up to 10%, and the
    // diagonal made the new row sums again.
    SparseMatrix next = first;
    Eigen::VectorXd degree = Eigen::VectorXd::Zero(next.rows());
    for (int c = 0; c < next.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(next, c); it; ++it) {
            if (it.row() == it.col()) continue;
            const double lo = std::min(it.row(), it.col()), hi = std::max(it.row(), it.col());
            it.valueRef() *= 1 + 0.1 * std::sin(lo * 0.7 + hi * 1.3);  // the same for (i, j) and (j, i)
            degree[it.row()] -= it.value();
        }
    for (int c = 0; c < next.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(next, c); it; ++it)
            if (it.row() == it.col()) it.valueRef() = degree[c] + 1e-3;
    for (double tolerance : {1e-4, 1e-10}) {
        const Eigen::VectorXd b = random_vector(next.rows(), 8);
        const Eigen::VectorXd x = solver.solve(next, b, tolerance);
        EXPECT_LE((next * x - b).norm() / b.norm(), tolerance);
    }
    EXPECT_EQ(solver.stats().factorizations, 1) << "the single-precision factor served both";
    EXPECT_EQ(solver.stats().preconditioned_solves, 2);
    EXPECT_EQ(solver.stats().single_precision_factors, 1);
}

}  // namespace
}  // namespace ccbn
