#include "optimize/newton_direction.h"
#include "util/disjoint_sets.h"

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

SparseMatrix laplacian(const RestrictedPowerDiagram& rpd, double shift) {
    const int n = rpd.site_count();
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(rpd.neighbours.size() * 2 + n);
    std::vector<double> diagonal(n, shift);
    for (const NeighbourPair& p : rpd.neighbours) {
        entries.emplace_back(p.i, p.j, -p.hessian);
        entries.emplace_back(p.j, p.i, -p.hessian);
        diagonal[p.i] += p.hessian;
        diagonal[p.j] += p.hessian;
    }
    for (int i = 0; i < n; ++i) entries.emplace_back(i, i, diagonal[i]);
    SparseMatrix L(n, n);
    L.setFromTriplets(entries.begin(), entries.end());
    return L;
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
    SparseMatrix L = laplacian(rpd, shift);

    out.dw = solver.solve(L, b, relative_residual);
    remove_piece_means(out.dw, out.piece_of_site, out.pieces);
    return out;
}

}  // namespace ccbn
