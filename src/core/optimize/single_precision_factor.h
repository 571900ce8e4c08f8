#pragma once
// A copy in single precision of CHOLMOD's supernodal Cholesky factor, to
// precondition the weight phase's conjugate gradients (weight_system_solver.h).
//
// Why: a CG iteration at a million sites is two triangular solves with a
// factor of some 60M entries, bound by the memory it reads (0.2 s, most of
// a CG iteration). In floats the factor is half the bytes. A preconditioner
// needs no more than single precision: CG itself, in double, reaches the
// residual asked of it, only perhaps in an iteration more.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

struct cholmod_factor_struct;

namespace ccbn {

class SinglePrecisionFactor {
public:
    /// The copy of a supernodal LL' factor; empty for any other kind (a
    /// simplicial factor, chosen for small systems, stays in double).
    static std::optional<SinglePrecisionFactor> copy_of(const cholmod_factor_struct& factor);

    /// z with A z = r up to single precision, where P A P' = L L'.
    void solve(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

    /// The two halves of that solve, on y in L's order (y[k] is row
    /// permutation()[k] of A), each over L's first `columns` columns only:
    /// forward solves L y' = y on them and leaves the rows below them updated
    /// (that is, minus the product of those rows of L with y'); backward then
    /// solves L' y'' = y' on them with the rows below taken as they stand.
    /// A matrix whose last rows couple to the outside world is solved this
    /// way with those rows' values filled in between (two_domain_factor.h).
    void forward_substitution(Eigen::VectorXf& y, int columns) const;
    void backward_substitution(Eigen::VectorXf& y, int columns) const;
    /// Row k of L is row permutation()[k] of A.
    const std::vector<int>& permutation() const { return permutation_; }

private:
    struct Supernode {
        int first_column, columns;  ///< the columns [first, first + columns) of L
        std::int64_t first_row;     ///< its rows' indices in rows_, the first `columns` its own
        int row_count;
        std::int64_t first_value;   ///< its values in values_, column-major, row_count by columns
    };
    using ColumnBlock = Eigen::Map<const Eigen::MatrixXf, 0, Eigen::OuterStride<>>;
    ColumnBlock values_of(const Supernode& s) const;

    std::vector<int> permutation_;  ///< row k of L is row permutation_[k] of A
    std::vector<Supernode> supernodes_;
    std::vector<int> rows_;
    std::vector<float> values_;
    mutable Eigen::VectorXf work_, gathered_;  ///< not shared: one solve at a time per copy
};

}  // namespace ccbn
