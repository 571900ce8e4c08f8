// The two-domain Cholesky factorization of the weight solver against dense
// solves in double: the level-set split (no edge between its halves), the
// partial substitutions it is built on, the factor itself (also with a half
// in several pieces), and the solver that uses it for large systems.
#include <gtest/gtest.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <random>

#include "grid_laplacian.h"
#include "optimize/breadth_first_numbering.h"
#include "optimize/level_set_split.h"
#include "optimize/single_precision_factor.h"
#include "optimize/two_domain_factor.h"
#include "optimize/weight_system_solver.h"

namespace ccbn {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using test::random_vector;

/// Condition number near 1e4, so that single precision is enough.
SparseMatrix shuffled_grid_laplacian(int w, int h, std::uint64_t seed) {
    return test::grid_laplacian({w, h, 0.5, 2.0, 1e-3, true}, seed);
}

/// The symmetric matrix with the given edges (weights drawn from [0.5, 2])
/// as a shifted Laplacian.
SparseMatrix laplacian_of_edges(int n, const std::vector<std::pair<int, int>>& edges, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> weight(0.5, 2.0);
    std::vector<Eigen::Triplet<double>> entries;
    std::vector<double> diagonal(n, 1e-3);
    for (auto [a, b] : edges) {
        const double c = weight(rng);
        entries.emplace_back(a, b, -c), entries.emplace_back(b, a, -c);
        diagonal[a] += c, diagonal[b] += c;
    }
    for (int i = 0; i < n; ++i) entries.emplace_back(i, i, diagonal[i]);
    SparseMatrix L(n, n);
    L.setFromTriplets(entries.begin(), entries.end());
    return L;
}

/// Which part of a split node k is in: 0, 1 or 2 (the separator).
int part_of(int k, int first, int second) { return k < first ? 0 : k < first + second ? 1 : 2; }

TEST(LevelSetSplit, NoEdgeJoinsTheHalvesAndEachHoldsNearlyHalfTheNodes) {
    const SparseMatrix L = shuffled_grid_laplacian(60, 40, 1);
    const std::optional<LevelSetSplit> split = level_set_split(L, 1000);
    ASSERT_TRUE(split);
    const int n = static_cast<int>(L.rows());
    EXPECT_EQ(split->first + split->second + split->separator, n);
    EXPECT_GE(split->first, LevelSetSplit::kLeastHalf * n);
    EXPECT_GE(split->second, LevelSetSplit::kLeastHalf * n);
    EXPECT_LE(split->separator, 2 * 60) << "a ring across the grid, not a blob";
    std::vector<int> seen(n, 0);
    for (int i = 0; i < n; ++i) {
        const int k = split->numbering.new_of_old[i];
        ASSERT_GE(k, 0);
        ASSERT_LT(k, n);
        ++seen[k];
        EXPECT_EQ(split->numbering.old_of_new[k], i);
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), n) << "a permutation";
    int crossing = 0;
    for (int c = 0; c < n; ++c)
        for (SparseMatrix::InnerIterator it(L, c); it; ++it) {
            const int a = part_of(split->numbering.new_of_old[c], split->first, split->second);
            const int b = part_of(split->numbering.new_of_old[it.row()], split->first, split->second);
            crossing += a + b == 1;
        }
    EXPECT_EQ(crossing, 0);
}

TEST(LevelSetSplit, NothingForADisconnectedGraphOrTooSmallASeparator) {
    EXPECT_FALSE(level_set_split(shuffled_grid_laplacian(60, 40, 2), 10));
    std::vector<std::pair<int, int>> edges;
    for (int i = 0; i + 1 < 100; ++i)
        if (i != 49) edges.emplace_back(i, i + 1);  // two paths of 50 nodes
    EXPECT_FALSE(level_set_split(laplacian_of_edges(100, edges, 3), 100));
    edges.emplace_back(49, 50);
    EXPECT_TRUE(level_set_split(laplacian_of_edges(100, edges, 3), 100)) << "one path splits";
}

/// Eigen's CHOLMOD wrapper with the factor in sight.
class ExposedSupernodal : public Eigen::CholmodSupernodalLLT<SparseMatrix> {
public:
    const cholmod_factor& factor() const { return *this->m_cholmodFactor; }
};

// With M = P A P' = [M11 M12; M21 M22] split after `columns` columns (in
// the middle of a supernode or not), forward on [b; 0] leaves -M21 M11^-1 b
// in the rows below, and backward with x2 there gives M11^-1 (b - M12 x2).
TEST(SinglePrecisionFactor, SubstitutionsOverTheFirstColumnsSolveTheLeadingBlock) {
    const SparseMatrix A = shuffled_grid_laplacian(30, 30, 4);
    ExposedSupernodal cholesky;
    cholesky.compute(A);
    ASSERT_EQ(cholesky.info(), Eigen::Success);
    const std::optional<SinglePrecisionFactor> single = SinglePrecisionFactor::copy_of(cholesky.factor());
    ASSERT_TRUE(single);
    const int n = static_cast<int>(A.rows());
    const std::vector<int>& perm = single->permutation();
    const Eigen::MatrixXd dense(A);
    Eigen::MatrixXd M(n, n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) M(r, c) = dense(perm[r], perm[c]);
    for (int columns : {n / 2, n / 2 + 7, n - 40}) {
        const int rest = n - columns;
        const Eigen::VectorXd b = random_vector(columns, columns);
        const Eigen::VectorXd x2 = random_vector(rest, columns + 1);
        const Eigen::LDLT<Eigen::MatrixXd> leading(M.topLeftCorner(columns, columns));
        Eigen::VectorXf y = Eigen::VectorXf::Zero(n);
        y.head(columns) = b.cast<float>();
        single->forward_substitution(y, columns);
        const Eigen::VectorXd below = -M.bottomLeftCorner(rest, columns) * leading.solve(b);
        EXPECT_LT((y.tail(rest).cast<double>() - below).norm() / below.norm(), 1e-4) << columns;
        y.tail(rest) = x2.cast<float>();
        single->backward_substitution(y, columns);
        const Eigen::VectorXd x1 = leading.solve(b - M.topRightCorner(columns, rest) * x2);
        EXPECT_LT((y.head(columns).cast<double>() - x1).norm() / x1.norm(), 1e-3) << columns;
    }
}

/// Solves with the factor against a dense solve in double.
void expect_solves_like_a_dense_solve(const SparseMatrix& L, const TwoDomainFactor& factor) {
    const Eigen::LDLT<Eigen::MatrixXd> reference{Eigen::MatrixXd(L)};
    for (std::uint64_t seed : {5, 6}) {
        const Eigen::VectorXd b = random_vector(L.rows(), seed);
        Eigen::VectorXd z;
        factor.solve(b, z);
        const Eigen::VectorXd x = reference.solve(b);
        EXPECT_LT((z - x).norm() / x.norm(), 1e-3);
        EXPECT_LT((L * z - b).norm() / b.norm(), 1e-4);
    }
}

TEST(TwoDomainFactor, SolvesLikeADenseSolveToSinglePrecision) {
    const SparseMatrix L = shuffled_grid_laplacian(50, 40, 7);
    const std::optional<LevelSetSplit> split = level_set_split(L, 1000);
    ASSERT_TRUE(split);
    const SparseMatrix lower = renumbered_lower_triangle(L, split->numbering);
    TwoDomainFactor::Cost cost;
    const std::optional<TwoDomainFactor> factor = TwoDomainFactor::factorize(lower, split->first, split->second, cost);
    ASSERT_TRUE(factor);
    expect_solves_like_a_dense_solve(SparseMatrix(lower.selfadjointView<Eigen::Lower>()), *factor);
    EXPECT_GT(cost.factor_entries, L.nonZeros() / 2);
    EXPECT_GT(cost.factor_flops, cost.factor_entries);
}

// The first half is two grids, a small one and a large one, that touch only
// the separator, a column between them and a third grid, the second half:
// the separator stays last in the half's factor all the same.
TEST(TwoDomainFactor, AHalfInSeveralPiecesIsSolvedToo) {
    struct Grid {
        int width, height, first;
        int node(int x, int y) const { return first + y * width + x; }
    };
    const Grid small{6, 6, 0}, large{14, 14, 36}, second{10, 20, 36 + 196};
    const int separator_offset = second.first + second.width * second.height, separator = 20;
    std::vector<std::pair<int, int>> edges;
    for (const Grid& g : {small, large, second})
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) {
                if (x + 1 < g.width) edges.emplace_back(g.node(x, y), g.node(x + 1, y));
                if (y + 1 < g.height) edges.emplace_back(g.node(x, y), g.node(x, y + 1));
            }
    for (int k = 0; k < separator; ++k) {
        const int s = separator_offset + k;
        if (k + 1 < separator) edges.emplace_back(s, s + 1);
        // The first half's pieces by their right columns, the second by its left one.
        edges.emplace_back(s, k < small.height ? small.node(small.width - 1, k) : large.node(large.width - 1, k - small.height));
        edges.emplace_back(s, second.node(0, k));
    }
    const SparseMatrix L = laplacian_of_edges(separator_offset + separator, edges, 8);
    const SparseMatrix lower = SparseMatrix(L.triangularView<Eigen::Lower>());
    TwoDomainFactor::Cost cost;
    const std::optional<TwoDomainFactor> factor = TwoDomainFactor::factorize(lower, second.first, 200, cost);
    ASSERT_TRUE(factor);
    expect_solves_like_a_dense_solve(L, *factor);
}

TEST(TwoDomainFactor, RefusesHalvesThatAnEdgeJoins) {
    const SparseMatrix L = shuffled_grid_laplacian(20, 20, 9);
    const SparseMatrix lower = SparseMatrix(L.triangularView<Eigen::Lower>());
    TwoDomainFactor::Cost cost;
    EXPECT_FALSE(TwoDomainFactor::factorize(lower, 150, 150, cost)) << "random halves of a grid touch";
    EXPECT_FALSE(TwoDomainFactor::factorize(lower, 0, 300, cost));
}

double relative_residual(const SparseMatrix& L, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
    return (L * x - b).norm() / b.norm();
}

TEST(WeightSystemSolver, LargeSystemsAreFactorizedInTwoDomainsAndSolvedToTheAskedResidual) {
    WeightSystemSolver solver(LinearSolver::Cholesky, 0, 0);
    const SparseMatrix L = test::grid_laplacian({40, 40, 0.5, 2.0, 1e-6, true}, 10);
    const Eigen::VectorXd b = random_vector(L.rows(), 11);
    for (double asked : {1e-4, 1e-10}) {
        WeightSystemSolver fresh(LinearSolver::Cholesky, 0, 0);
        EXPECT_LE(relative_residual(L, fresh.solve(L, b, asked), b), asked);
        EXPECT_EQ(fresh.stats().two_domain_factors, 1);
        EXPECT_EQ(fresh.stats().factorizations, 1);
    }
    // The next system, in the factor's numbering, by CG on the same factor.
    solver.solve(L, b, 1e-6);
    const NodeNumbering* numbering = solver.numbering_for(L.rows());
    ASSERT_NE(numbering, nullptr);
    const SparseMatrix next = test::grid_laplacian({40, 40, 0.6, 1.8, 1e-6, true}, 10);
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(L.rows());
    for (int i = 0; i < L.rows(); ++i) P.indices()[i] = numbering->new_of_old[i];
    SparseMatrix renumbered;
    renumbered = next.twistedBy(P);
    EXPECT_LE(relative_residual(next, solver.solve(renumbered, b, 1e-8, numbering), b), 1e-8);
    EXPECT_EQ(solver.stats().factorizations, 1);
    EXPECT_EQ(solver.stats().preconditioned_solves, 2) << "the first solve's CG, then this one";
}

TEST(WeightSystemSolver, AGraphThatDoesNotSplitIsFactorizedWhole) {
    std::vector<std::pair<int, int>> edges;
    for (int i = 0; i + 1 < 400; ++i)
        if (i != 199) edges.emplace_back(i, i + 1);  // two paths
    const SparseMatrix L = laplacian_of_edges(400, edges, 12);
    WeightSystemSolver solver(LinearSolver::Cholesky, 0, 0);
    const Eigen::VectorXd b = random_vector(L.rows(), 13);
    EXPECT_LE(relative_residual(L, solver.solve(L, b, 1e-4), b), 1e-10) << "exact";
    EXPECT_EQ(solver.stats().two_domain_factors, 0);
    EXPECT_EQ(solver.stats().factorizations, 1);
}

}  // namespace
}  // namespace ccbn
