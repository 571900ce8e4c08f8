#include "optimize/newton_direction.h"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <cmath>
#include <numeric>

#include "util/errors.h"

namespace ccbn {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

int find_root(std::vector<int>& parent, int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

int label_pieces(const RestrictedPowerDiagram& rpd, std::vector<int>& piece) {
    const int n = rpd.site_count();
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    for (const NeighbourPair& p : rpd.neighbours) parent[find_root(parent, p.i)] = find_root(parent, p.j);
    piece.assign(n, -1);
    std::vector<int> id(n, -1);
    int count = 0;
    for (int i = 0; i < n; ++i) {
        int root = find_root(parent, i);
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

NewtonDirection newton_direction(const RestrictedPowerDiagram& rpd, const Eigen::VectorXd& rhs, LinearSolver solver) {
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

    if (solver == LinearSolver::Cholesky) {
        // CHOLMOD's automatic choice, with two settings measured on the bunny
        // (2 threads): AMD alone, because its default also tries METIS when
        // AMD fills much, which cost 500 ms of analysis at 100K sites for a
        // 20% smaller factor; and the supernodal method only from 150 flops
        // per factor entry up (CHOLMOD: 40). At 10K sites, 78 flops per entry,
        // the simplicial factorization took 9 ms against 26-33 ms supernodal;
        // at 100K, 261 per entry, supernodal is faster.
        Eigen::CholmodDecomposition<SparseMatrix> cholesky;
        cholesky.setMode(Eigen::CholmodAuto);
        cholesky.cholmod().nmethods = 1;
        cholesky.cholmod().method[0].ordering = CHOLMOD_AMD;
        cholesky.cholmod().supernodal_switch = 150;
        cholesky.compute(L);
        if (cholesky.info() != Eigen::Success) throw SolverError("the weight Hessian could not be factorized");
        out.dw = cholesky.solve(b);
    } else {
        Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg(L);
        cg.setTolerance(1e-12);
        cg.setMaxIterations(5000);
        out.dw = cg.solve(b);
        if (cg.info() != Eigen::Success && cg.error() > 1e-6)
            throw SolverError("conjugate gradients did not converge on the weight Hessian");
    }
    remove_piece_means(out.dw, out.piece_of_site, out.pieces);
    return out;
}

}  // namespace ccbn
