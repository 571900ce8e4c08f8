// The weight phase's linear solver against a dense reference: the exact
// factorized solve, the conjugate gradients preconditioned by the factor of
// an earlier, different Laplacian, and the refactorization when that factor
// is too far off.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "grid_laplacian.h"
#include "optimize/breadth_first_numbering.h"
#include "optimize/weight_system_solver.h"
#include "util/symmetric_product.h"

namespace ccbn {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// A shifted weighted Laplacian of a w x h grid with diagonals, its
/// edge weights drawn from [lo, hi].
SparseMatrix grid_laplacian(int w, int h, double lo, double hi, std::uint64_t seed) {
    return test::grid_laplacian({w, h, lo, hi}, seed);
}

Eigen::VectorXd random_rhs(int n, std::uint64_t seed) { return test::random_vector(n, seed); }

double relative_residual(const SparseMatrix& L, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
    return (L * x - b).norm() / b.norm();
}

/// A solver that reuses factors at any size, holding the factor of `first`.
WeightSystemSolver solver_holding_factor_of(const SparseMatrix& first) {
    WeightSystemSolver solver(LinearSolver::Cholesky, 0);
    solver.solve(first, random_rhs(first.rows(), 99), 1e-6);
    return solver;
}

TEST(WeightSystemSolver, FactorizedSolveMatchesADenseSolve) {
    const SparseMatrix L = grid_laplacian(20, 15, 0.5, 2.0, 1);
    const Eigen::VectorXd b = random_rhs(L.rows(), 2);
    WeightSystemSolver solver(LinearSolver::Cholesky, 0);
    const Eigen::VectorXd x = solver.solve(L, b, 1e-6);
    const Eigen::VectorXd reference = Eigen::MatrixXd(L).ldlt().solve(b);
    EXPECT_LT((x - reference).norm() / reference.norm(), 1e-9);
    EXPECT_EQ(solver.stats().factorizations, 1);
    EXPECT_EQ(solver.stats().preconditioned_solves, 0);
}

TEST(WeightSystemSolver, AnEarlierFactorPreconditionsTheNextSystemToTheAskedResidual) {
    WeightSystemSolver solver = solver_holding_factor_of(grid_laplacian(30, 30, 0.5, 2.0, 3));
    // The same graph with every edge weight changed by up to 20%.
    SparseMatrix next = grid_laplacian(30, 30, 0.5, 2.0, 3);
    const SparseMatrix change = grid_laplacian(30, 30, 0.8, 1.2, 5);
    next = next.cwiseProduct(change.cwiseAbs());
    for (int i = 0; i < next.rows(); ++i) next.coeffRef(i, i) = 0;
    Eigen::VectorXd row_sums = -(next * Eigen::VectorXd::Ones(next.rows()));
    for (int i = 0; i < next.rows(); ++i) next.coeffRef(i, i) = row_sums[i] + 1e-6;

    const Eigen::VectorXd b = random_rhs(next.rows(), 6);
    for (double tolerance : {1e-4, 1e-8}) {
        const Eigen::VectorXd x = solver.solve(next, b, tolerance);
        EXPECT_LE(relative_residual(next, x, b), tolerance);
        const Eigen::VectorXd reference = Eigen::MatrixXd(next).ldlt().solve(b);
        EXPECT_LT((next * (x - reference)).norm() / b.norm(), 2 * tolerance);
    }
    EXPECT_EQ(solver.stats().factorizations, 1) << "the first factor was good enough for both";
    EXPECT_EQ(solver.stats().preconditioned_solves, 2);
    EXPECT_GT(solver.stats().cg_iterations, 2);
    // Each part of the work is timed where it happens (the report's split).
    EXPECT_GT(solver.stats().analysis_seconds, 0);
    EXPECT_GT(solver.stats().factorization_seconds, 0);
    EXPECT_GT(solver.stats().cg_seconds, 0);
}

TEST(WeightSystemSolver, AFactorTooFarOffIsReplacedAndTheSolveStaysExact) {
    WeightSystemSolver solver = solver_holding_factor_of(grid_laplacian(30, 30, 1.0, 1.0, 7));
    // Edge weights spread over eight orders of magnitude: the uniform
    // Laplacian's factor is a poor preconditioner for this one.
    SparseMatrix far = grid_laplacian(30, 30, 1e-4, 1e4, 9);
    const Eigen::VectorXd b = random_rhs(far.rows(), 10);
    const Eigen::VectorXd x = solver.solve(far, b, 1e-10);
    // Its condition number is near 1e14: a dense solve's rounding sets the bar.
    const Eigen::VectorXd dense = Eigen::MatrixXd(far).ldlt().solve(b);
    EXPECT_LE(relative_residual(far, x, b), std::max(1e-10, 10 * relative_residual(far, dense, b)));
    EXPECT_EQ(solver.stats().factorizations, 2);
    EXPECT_EQ(solver.stats().preconditioned_solves, 1);
    // A smaller system than the factor: factorized afresh, not preconditioned.
    const SparseMatrix small = grid_laplacian(10, 10, 0.5, 2.0, 11);
    const Eigen::VectorXd bs = random_rhs(small.rows(), 12);
    EXPECT_LE(relative_residual(small, solver.solve(small, bs, 1e-6), bs), 1e-9);
    EXPECT_EQ(solver.stats().factorizations, 3);
}

/// L with its nodes renumbered: node i becomes numbering.new_of_old[i].
SparseMatrix renumbered(const SparseMatrix& L, const NodeNumbering& numbering) {
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(L.rows());
    for (int i = 0; i < L.rows(); ++i) P.indices()[i] = numbering.new_of_old[i];
    SparseMatrix out;
    out = L.twistedBy(P);
    return out;
}

// The path a weight phase takes: each system built in the numbering of the
// factor before it (numbering_for), the right-hand side and the solution
// in the sites' order, through CG and through a refactorization.
TEST(WeightSystemSolver, SystemsBuiltInTheFactorsNumberingAreSolvedInTheSitesOrder) {
    const SparseMatrix first = test::grid_laplacian({30, 30, 1.0, 1.0, 1e-6, true}, 15);
    WeightSystemSolver solver = solver_holding_factor_of(first);
    ASSERT_EQ(solver.numbering_for(first.rows() + 1), nullptr);
    const NodeNumbering* numbering = solver.numbering_for(first.rows());
    ASSERT_NE(numbering, nullptr);
    EXPECT_NE(numbering->new_of_old[0], 1) << "a shuffled grid's numbering is not the identity";

    const SparseMatrix next = test::grid_laplacian({30, 30, 0.8, 1.25, 1e-6, true}, 15);  // same graph, other weights
    const Eigen::VectorXd b = random_rhs(next.rows(), 16);
    const Eigen::VectorXd x = solver.solve(renumbered(next, *numbering), b, 1e-8, numbering);
    EXPECT_LE(relative_residual(next, x, b), 1e-8);
    EXPECT_EQ(solver.stats().preconditioned_solves, 1);
    EXPECT_EQ(solver.stats().factorizations, 1);

    // Far off: refactorized, from a system in the old factor's numbering.
    const SparseMatrix far = test::grid_laplacian({30, 30, 1e-4, 1e4, 1e-6, true}, 15);
    numbering = solver.numbering_for(far.rows());
    const NodeNumbering before = *numbering;
    const Eigen::VectorXd y = solver.solve(renumbered(far, before), b, 1e-10, numbering);
    const Eigen::VectorXd dense = Eigen::MatrixXd(far).ldlt().solve(b);
    EXPECT_LE(relative_residual(far, y, b), std::max(1e-10, 10 * relative_residual(far, dense, b)));
    EXPECT_EQ(solver.stats().factorizations, 2);
    EXPECT_EQ(solver.stats().preconditioned_solves, 2);
    // The new factor's numbering is of the sites, not of the old numbering:
    // with it, the same system is solved by CG again, to its rounding.
    const SparseMatrix again = renumbered(far, *solver.numbering_for(far.rows()));
    const Eigen::VectorXd z = solver.solve(again, b, 1e-8, solver.numbering_for(far.rows()));
    EXPECT_LE(relative_residual(far, z, b), std::max(1e-8, 10 * relative_residual(far, dense, b)));
    EXPECT_EQ(solver.stats().factorizations, 2);
    EXPECT_EQ(solver.stats().preconditioned_solves, 3);
}

TEST(SymmetricProduct, MatchesEigensProductCompressedOrNot) {
    SparseMatrix L = test::grid_laplacian({120, 90, 0.5, 2.0, 1e-6, true}, 17);
    const Eigen::VectorXd x = random_rhs(L.rows(), 18);
    const Eigen::VectorXd reference = L * x;
    EXPECT_LT((symmetric_product(L, x) - reference).norm(), 1e-13 * reference.norm());
    L.coeffRef(0, 0) += 0;  // still compressed
    L.uncompress();
    EXPECT_LT((symmetric_product(L, x) - reference).norm(), 1e-13 * reference.norm());
}

TEST(WeightSystemSolver, BelowTheSizeThresholdEverySystemIsFactorized) {
    WeightSystemSolver solver(LinearSolver::Cholesky, 10000);
    const SparseMatrix L = grid_laplacian(20, 20, 0.5, 2.0, 13);
    const Eigen::VectorXd b = random_rhs(L.rows(), 14);
    solver.solve(L, b, 1e-4);
    const Eigen::VectorXd x = solver.solve(L, b, 1e-4);
    EXPECT_LE(relative_residual(L, x, b), 1e-10) << "an exact solve, not a 1e-4 one";
    EXPECT_EQ(solver.stats().factorizations, 2);
    EXPECT_EQ(solver.numbering_for(L.rows()), nullptr) << "built in the sites' order, as a fresh solver's are";
}

}  // namespace
}  // namespace ccbn
