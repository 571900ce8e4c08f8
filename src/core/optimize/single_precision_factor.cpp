#include "optimize/single_precision_factor.h"

#include <cholmod.h>

#include <algorithm>

namespace ccbn {

std::optional<SinglePrecisionFactor> SinglePrecisionFactor::copy_of(const cholmod_factor_struct& L) {
    if (!L.is_super || !L.is_ll || L.xtype != CHOLMOD_REAL || L.dtype != CHOLMOD_DOUBLE || L.itype != CHOLMOD_INT)
        return std::nullopt;
    SinglePrecisionFactor f;
    const int* perm = static_cast<const int*>(L.Perm);
    f.permutation_.assign(perm, perm + L.n);
    const int* super = static_cast<const int*>(L.super);
    const int* pi = static_cast<const int*>(L.pi);
    const int* px = static_cast<const int*>(L.px);
    const int* s = static_cast<const int*>(L.s);
    const double* x = static_cast<const double*>(L.x);
    f.supernodes_.resize(L.nsuper);
    for (size_t k = 0; k < L.nsuper; ++k)
        f.supernodes_[k] = {super[k], super[k + 1] - super[k], pi[k], pi[k + 1] - pi[k], px[k]};
    f.rows_.assign(s, s + pi[L.nsuper]);
    // px[nsuper] counts the values of all supernodes (CHOLMOD's xsize may be larger).
    f.values_.assign(x, x + px[L.nsuper]);  // converted as copied: no pass to zero them first
    f.work_.resize(L.n);
    return f;
}

SinglePrecisionFactor::ColumnBlock SinglePrecisionFactor::values_of(const Supernode& s) const {
    return ColumnBlock(values_.data() + s.first_value, s.row_count, s.columns, Eigen::OuterStride<>(s.row_count));
}

void SinglePrecisionFactor::solve(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
    const int n = static_cast<int>(permutation_.size());
    Eigen::VectorXf& y = work_;
    for (int k = 0; k < n; ++k) y[k] = static_cast<float>(r[permutation_[k]]);
    forward_substitution(y, n);
    backward_substitution(y, n);
    z.resize(n);
    for (int k = 0; k < n; ++k) z[permutation_[k]] = y[k];
}

// Supernode by supernode, each over its columns before `columns`: the
// diagonal block's triangle, then the rows below those columns (the rest of
// the supernode's own ones, and those listed below it) update y there.
void SinglePrecisionFactor::forward_substitution(Eigen::VectorXf& y, int columns) const {
    for (const Supernode& s : supernodes_) {
        const int own = std::min(s.columns, columns - s.first_column);
        if (own <= 0) break;
        const ColumnBlock block = values_of(s);
        auto solved = y.segment(s.first_column, own);
        block.topLeftCorner(own, own).triangularView<Eigen::Lower>().solveInPlace(solved);
        const int below = s.row_count - own;
        if (below == 0) continue;
        gathered_.noalias() = block.bottomLeftCorner(below, own) * solved;
        const int* rows = rows_.data() + s.first_row + own;
        for (int k = 0; k < below; ++k) y[rows[k]] -= gathered_[k];
    }
}

void SinglePrecisionFactor::backward_substitution(Eigen::VectorXf& y, int columns) const {
    for (auto it = supernodes_.rbegin(); it != supernodes_.rend(); ++it) {
        const Supernode& s = *it;
        const int own = std::min(s.columns, columns - s.first_column);
        if (own <= 0) continue;
        const ColumnBlock block = values_of(s);
        auto solved = y.segment(s.first_column, own);
        const int below = s.row_count - own;
        if (below > 0) {
            gathered_.resize(below);
            const int* rows = rows_.data() + s.first_row + own;
            for (int k = 0; k < below; ++k) gathered_[k] = y[rows[k]];
            solved.noalias() -= block.bottomLeftCorner(below, own).transpose() * gathered_;
        }
        block.topLeftCorner(own, own).triangularView<Eigen::Lower>().transpose().solveInPlace(solved);
    }
}

}  // namespace ccbn
