#pragma once
// A Cholesky factorization of a large weight Laplacian in two halves at
// once, to precondition the weight phase's conjugate gradients
// (weight_system_solver.h).
//
// Why: CHOLMOD factorizes on one core (its BLAS calls are too small to gain
// from threads: 9.1 s against 8.4 s for two factorizations at a million
// sites), so on this 2-core machine the other core sat idle through the
// weight phase's most expensive step. With its nodes split into two halves
// that no edge joins and the separator between them (level_set_split.h),
//
//     L = [ A  0  E ]        A, B: the halves' blocks
//         [ 0  B  F ]        C: the separator's
//         [ E' F' C ]
//
// the halves are factorized at the same time, each together with the
// separator's rows: [A E; E' D_A] with D_A a diagonal that keeps it
// definite, the separator numbered last. The last block of that factor,
// G_A G_A' = D_A - E' A^-1 E, gives the halves' parts of the separator's
// Schur complement S = C - E' A^-1 E - F' B^-1 F, which is factorized dense.
// A solve then runs the halves' forward substitutions at once, solves with
// S's factor, and runs their backward substitutions at once. The halves'
// factors are kept in single precision (single_precision_factor.h).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>

#include "optimize/single_precision_factor.h"

namespace ccbn {

class TwoDomainFactor {
public:
    struct Cost {
        double analysis_seconds = 0;  ///< ordering and symbolic analysis (the slower half's)
        double factor_entries = 0;
        double factor_flops = 0;
    };

    /// The factor of L (its lower triangle is read, each column's rows
    /// sorted) whose nodes are [first half, second half, separator], of
    /// sizes `first`, `second` and the rest; no edge may join the halves.
    /// Each half is ordered for its own factorization (CAMD).
    /// Nothing if that is not so or a block is not definite in floating
    /// point.
    static std::optional<TwoDomainFactor> factorize(const Eigen::SparseMatrix<double>& L, int first, int second,
                                                    Cost& cost);

    /// z with L z = r up to single precision.
    void solve(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

private:
    /// A half with the separator's rows: nodes [offset, offset + size) of L,
    /// then the separator's, numbered last in its factor.
    struct Half {
        SinglePrecisionFactor factor;
        int offset = 0, size = 0;
        mutable Eigen::VectorXf work;  ///< the solve's, in the factor's order
        void forward(const Eigen::VectorXd& r) const;
        void backward(const Eigen::VectorXf& separator_values, Eigen::VectorXd& z) const;
    };

    TwoDomainFactor() = default;

    Half first_, second_;
    int separator_offset_ = 0;
    Eigen::MatrixXf schur_factor_;  ///< lower triangle of S's Cholesky factor
};

}  // namespace ccbn
