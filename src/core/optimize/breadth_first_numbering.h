#pragma once
// A numbering of a symmetric sparse matrix's nodes in breadth-first order,
// for the weight phase's Cholesky factorizations (weight_system_solver.h).
//
// Why: the weight Laplacian comes numbered as the sites are, and they are in
// no spatial order (random points, or the user's file). On such a matrix
// CHOLMOD's AMD ordering misses the cache at every step, and its ties fall
// badly. On a shuffled 1M-node grid Laplacian (2 threads, a slow hour),
// renumbering it breadth first took the analysis from 7.8-9.7 s to 1.1-2.0 s
// and the factor from 78.7M entries and 56 Gflop to 67.8M and 41 Gflop; the
// numbering itself costs 0.25 s. (A Morton order of the points did no better:
// 72.6M entries, 43 Gflop.) The systems that CG then solves with that factor
// are built in its numbering too: a product with the 1M-site bunny's
// Laplacian took 0.13-0.15 s in the sites' order, 0.04 s renumbered.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace ccbn {

struct NodeNumbering {
    std::vector<int> new_of_old, old_of_new;

    /// v, renumbered: entry k is v[old_of_new[k]].
    Eigen::VectorXd to_new(const Eigen::VectorXd& v) const;
    /// The inverse of to_new.
    Eigen::VectorXd to_old(const Eigen::VectorXd& v) const;
};

/// `second` after `first`: node i goes to second.new_of_old[first.new_of_old[i]].
NodeNumbering composed(const NodeNumbering& first, const NodeNumbering& second);

/// Nodes in the order a breadth-first search reaches them (the lowest
/// unreached node starts each connected part). Deterministic.
NodeNumbering breadth_first_numbering(const Eigen::SparseMatrix<double>& A);

/// The lower triangle of P A P' for the numbering's permutation P, from a
/// matrix A that stores both triangles; each column's rows sorted.
Eigen::SparseMatrix<double> renumbered_lower_triangle(const Eigen::SparseMatrix<double>& A,
                                                      const NodeNumbering& numbering);

}  // namespace ccbn
