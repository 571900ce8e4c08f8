#pragma once
// A split of a sparse symmetric matrix's graph into two halves that no edge
// joins and the separator between them, for the two-domain Cholesky
// factorization (two_domain_factor.h).
//
// The separator is one level set of a breadth-first search from a far node
// (the last one a search from node 0 reaches): no edge skips a level, so the
// levels before it and those after it are not joined. Of the levels that
// leave each half at least `kLeastHalf` of the nodes, the smallest is taken.
// On the weight Laplacian of a surface's diagram the level sets are rings
// across the surface, some sqrt(n) nodes: at a million sites on the bunny,
// 1700-1900 of them.
//
// (The top of the elimination tree of the whole matrix's AMD ordering also
// splits it, and keeps AMD's flops, but its separator was twice as large,
// 3300-3800 nodes, and its dense blocks cost more than the halves saved.)
#include <Eigen/SparseCore>
#include <optional>

#include "optimize/breadth_first_numbering.h"

namespace ccbn {

struct LevelSetSplit {
    static constexpr double kLeastHalf = 0.45;  ///< of the nodes, in each half

    /// The nodes renumbered as [first half, second half, separator], each
    /// part in the order the search reaches them.
    NodeNumbering numbering;
    int first = 0, second = 0, separator = 0;  ///< the parts' sizes
};

/// The split of A's graph (A stores both triangles), or nothing if the
/// graph is not connected or no level set is at most `largest_separator`
/// nodes with both halves large enough.
std::optional<LevelSetSplit> level_set_split(const Eigen::SparseMatrix<double>& A, int largest_separator);

}  // namespace ccbn
