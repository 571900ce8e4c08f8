#include "optimize/newton_direction.h"
#include "optimize/breadth_first_numbering.h"
#include "util/disjoint_sets.h"
#include "util/sparse_columns.h"

#include <Eigen/SparseCore>
#include <cmath>
#include <numeric>

namespace ccbn {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

int label_pieces(const RestrictedPowerDiagram& rpd, std::vector<int>& piece) {
    const int n = rpd.site_count();
    DisjointSets parts(n);
    for (const NeighbourPair& p : rpd.neighbours) parts.join(p.i, p.j);
    piece.assign(n, -1);
    std::vector<int> id(n, -1);
    int count = 0;
    for (int i = 0; i < n; ++i) {
        int root = parts.find(i);
        if (id[root] < 0) id[root] = count++;
        piece[i] = id[root];
    }
    return count;
}

/// Removes the mean of `v` on every piece; returns the removed part.
Eigen::VectorXd remove_piece_means(Eigen::VectorXd& v, const std::vector<int>& piece, int pieces) {
    std::vector<double> sum(pieces, 0.0);
    std::vector<int> count(pieces, 0);
    for (int i = 0; i < v.size(); ++i) sum[piece[i]] += v[i], ++count[piece[i]];
    Eigen::VectorXd removed(v.size());
    for (int i = 0; i < v.size(); ++i) {
        removed[i] = sum[piece[i]] / count[piece[i]];
        v[i] -= removed[i];
    }
    return removed;
}

}  // namespace

/// L = D - H + shift I, written straight into its columns: at a million
/// sites, going through triplets took 0.6 s per Newton step. The pairs come
/// in the diagram's order, not by index, so each column's few rows are
/// sorted after.
SparseMatrix weight_laplacian(const RestrictedPowerDiagram& rpd, double shift, const NodeNumbering* numbering) {
    const int n = rpd.site_count();
    const std::vector<NeighbourPair>& pairs = rpd.neighbours;
    auto node = [numbering](int site) { return numbering ? numbering->new_of_old[site] : site; };
    std::vector<int> degree(n, 0);
    for (const NeighbourPair& p : pairs) ++degree[node(p.i)], ++degree[node(p.j)];
    SparseMatrix L(n, n);
    L.resizeNonZeros(static_cast<Eigen::Index>(2 * pairs.size() + n));
    int* start = L.outerIndexPtr();
    start[0] = 0;
    for (int c = 0; c < n; ++c) start[c + 1] = start[c] + degree[c] + 1;
    std::vector<int> next(start, start + n);
    int* row = L.innerIndexPtr();
    double* value = L.valuePtr();
    std::vector<double> diagonal(n, shift);
    for (const NeighbourPair& p : pairs) {
        const int i = node(p.i), j = node(p.j);
        row[next[j]] = i, value[next[j]++] = -p.hessian;
        row[next[i]] = j, value[next[i]++] = -p.hessian;
        diagonal[i] += p.hessian;
        diagonal[j] += p.hessian;
    }
    for (int c = 0; c < n; ++c) row[next[c]] = c, value[next[c]] = diagonal[c];
    sort_rows_in_columns(L);
    return L;
}

NewtonDirection newton_direction(const RestrictedPowerDiagram& rpd, const Eigen::VectorXd& rhs,
                                 WeightSystemSolver& solver, double relative_residual) {
    NewtonDirection out;
    out.pieces = label_pieces(rpd, out.piece_of_site);
    Eigen::VectorXd b = rhs;
    out.unsolvable_norm = remove_piece_means(b, out.piece_of_site, out.pieces).norm();

    // A shift far below the Hessian's scale makes L definite; the constant
    // part it lets through is removed below (uniform weight shifts per piece
    // do not change that piece's cells).
    double scale = 0;
    for (const NeighbourPair& p : rpd.neighbours) scale = std::max(scale, p.hessian);
    const double shift = std::max(scale, 1e-300) * 1e-10;
    const NodeNumbering* numbering = solver.numbering_for(rpd.site_count());
    SparseMatrix L = weight_laplacian(rpd, shift, numbering);

    out.dw = solver.solve(L, b, relative_residual, numbering);
    remove_piece_means(out.dw, out.piece_of_site, out.pieces);
    return out;
}

}  // namespace ccbn
