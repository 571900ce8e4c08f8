// The breadth-first renumbering of the weight Laplacian, against a
// brute-force reference: a permutation, in the order of graph distance
// from each part's lowest node, and the renumbered lower triangle equal
// to Eigen's own symmetric permutation of the matrix.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <algorithm>

#include "grid_laplacian.h"
#include "optimize/breadth_first_numbering.h"
#include "optimize/weight_system_solver.h"

namespace ccbn {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// Graph distances from `root` by relaxing every edge until nothing changes
/// (quadratic, for a small matrix); -1 where it does not reach.
std::vector<int> distances_from(const SparseMatrix& A, int root) {
    std::vector<int> d(A.rows(), -1);
    d[root] = 0;
    for (bool changed = true; changed;) {
        changed = false;
        for (int c = 0; c < A.outerSize(); ++c)
            for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
                const int r = static_cast<int>(it.row());
                if (d[c] >= 0 && (d[r] < 0 || d[r] > d[c] + 1)) d[r] = d[c] + 1, changed = true;
            }
    }
    return d;
}

/// Two shuffled grids side by side, not connected: two parts.
SparseMatrix two_shuffled_grids() {
    const SparseMatrix a = test::grid_laplacian({9, 7, 0.5, 2.0, 1e-6, true}, 3);
    const SparseMatrix b = test::grid_laplacian({5, 11, 0.5, 2.0, 1e-6, true}, 4);
    std::vector<Eigen::Triplet<double>> entries;
    for (int c = 0; c < a.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(a, c); it; ++it) entries.emplace_back(it.row(), c, it.value());
    const int offset = static_cast<int>(a.rows());
    for (int c = 0; c < b.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(b, c); it; ++it)
            entries.emplace_back(it.row() + offset, c + offset, it.value());
    // Interleave the two parts' nodes, so that part 2 holds low numbers too.
    const int n = offset + static_cast<int>(b.rows());
    std::vector<int> label(n);
    for (int i = 0; i < n; ++i) label[i] = (i * 37) % n;  // 37 and 118 are coprime
    for (auto& e : entries) e = Eigen::Triplet<double>(label[e.row()], label[e.col()], e.value());
    SparseMatrix A(n, n);
    A.setFromTriplets(entries.begin(), entries.end());
    return A;
}

TEST(BreadthFirstNumbering, VisitsEachPartInOrderOfDistanceFromItsLowestNode) {
    const SparseMatrix A = two_shuffled_grids();
    const int n = static_cast<int>(A.rows());
    const NodeNumbering numbering = breadth_first_numbering(A);
    ASSERT_EQ(static_cast<int>(numbering.new_of_old.size()), n);
    ASSERT_EQ(static_cast<int>(numbering.old_of_new.size()), n);
    for (int i = 0; i < n; ++i) ASSERT_EQ(numbering.old_of_new[numbering.new_of_old[i]], i);

    const std::vector<int> from_first = distances_from(A, 0);
    const int first_part = static_cast<int>(std::count_if(from_first.begin(), from_first.end(), [](int d) { return d >= 0; }));
    ASSERT_EQ(first_part, 63);  // the 9 x 7 grid holds node 0
    int second_root = 0;
    while (from_first[second_root] >= 0) ++second_root;
    const std::vector<int> from_second = distances_from(A, second_root);

    EXPECT_EQ(numbering.old_of_new[0], 0);
    EXPECT_EQ(numbering.old_of_new[first_part], second_root);
    for (int k = 1; k < n; ++k) {
        const int previous = numbering.old_of_new[k - 1], node = numbering.old_of_new[k];
        if (k < first_part) {
            EXPECT_LE(from_first[previous], from_first[node]) << k;
        } else if (k > first_part) {
            EXPECT_LE(from_second[previous], from_second[node]) << k;
        }
    }
}

TEST(BreadthFirstNumbering, RenumberedLowerTriangleIsThatOfTheSymmetricPermutation) {
    const SparseMatrix A = two_shuffled_grids();
    const NodeNumbering numbering = breadth_first_numbering(A);
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(A.rows());
    for (int i = 0; i < A.rows(); ++i) P.indices()[i] = numbering.new_of_old[i];
    SparseMatrix reference;
    reference = A.twistedBy(P);
    const SparseMatrix expected = reference.triangularView<Eigen::Lower>();
    const SparseMatrix lower = renumbered_lower_triangle(A, numbering);
    ASSERT_EQ(lower.nonZeros(), expected.nonZeros());
    EXPECT_EQ((Eigen::MatrixXd(lower) - Eigen::MatrixXd(expected)).cwiseAbs().maxCoeff(), 0.0);
    for (int c = 0; c < lower.outerSize(); ++c)  // rows sorted, as CHOLMOD wants them
        for (int k = lower.outerIndexPtr()[c] + 1; k < lower.outerIndexPtr()[c + 1]; ++k)
            EXPECT_LT(lower.innerIndexPtr()[k - 1], lower.innerIndexPtr()[k]);

    const Eigen::VectorXd v = test::random_vector(static_cast<int>(A.rows()), 8);
    const Eigen::VectorXd renumbered = numbering.to_new(v);
    EXPECT_EQ((numbering.to_old(renumbered) - v).norm(), 0.0);
    EXPECT_EQ((renumbered - P * v).norm(), 0.0);
}

// What the renumbering is for: on nodes numbered at random, the factor is
// as small as on the grid's own numbering (without it, AMD fills 16% more
// on a shuffled 1M-node grid).
TEST(BreadthFirstNumbering, ShuffledNodesFactorAsSparselyAsOrderedOnes) {
    double entries[2];
    for (bool shuffled : {false, true}) {
        const SparseMatrix L = test::grid_laplacian({300, 300, 0.5, 2.0, 1e-6, shuffled}, 5);
        WeightSystemSolver solver(LinearSolver::Cholesky, 0);
        const Eigen::VectorXd b = test::random_vector(static_cast<int>(L.rows()), 6);
        const Eigen::VectorXd x = solver.solve(L, b, 1e-6);
        EXPECT_LT((L * x - b).norm() / b.norm(), 1e-10);
        entries[shuffled] = solver.stats().factor_entries;
    }
    EXPECT_GT(entries[0], 0);
    EXPECT_LT(entries[1], 1.05 * entries[0]) << entries[0] << " " << entries[1];
}

}  // namespace
}  // namespace ccbn
