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

private:
    struct Supernode {
        int first_column, columns;  ///< the columns [first, first + columns) of L
        std::int64_t first_row;     ///< its rows' indices in rows_, the first `columns` its own
        int row_count;
        std::int64_t first_value;   ///< its values in values_, column-major, row_count by columns
        int rows_below() const { return row_count - columns; }
    };
    using ColumnBlock = Eigen::Map<const Eigen::MatrixXf, 0, Eigen::OuterStride<>>;
    ColumnBlock values_of(const Supernode& s) const;
    /// The indices of the rows below s's own.
    const int* rows_below(const Supernode& s) const { return rows_.data() + s.first_row + s.columns; }

    std::vector<int> permutation_;  ///< row k of L is row permutation_[k] of A
    std::vector<Supernode> supernodes_;
    std::vector<int> rows_;
    std::vector<float> values_;
    mutable Eigen::VectorXf work_, gathered_;
};

}  // namespace ccbn
