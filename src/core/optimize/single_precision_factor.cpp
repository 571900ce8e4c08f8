#include "optimize/single_precision_factor.h"

#include <cholmod.h>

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
    f.values_.resize(static_cast<size_t>(px[L.nsuper]));
    for (size_t k = 0; k < f.values_.size(); ++k) f.values_[k] = static_cast<float>(x[k]);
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
    // L y' = y, supernode by supernode: the diagonal block's triangle, then
    // its rows below update the columns further on.
    for (const Supernode& s : supernodes_) {
        const ColumnBlock block = values_of(s);
        auto own = y.segment(s.first_column, s.columns);
        block.topRows(s.columns).triangularView<Eigen::Lower>().solveInPlace(own);
        const int below = s.rows_below();
        if (below == 0) continue;
        gathered_.noalias() = block.bottomRows(below) * own;
        const int* rows = rows_below(s);
        for (int k = 0; k < below; ++k) y[rows[k]] -= gathered_[k];
    }
    // L' y'' = y', in reverse.
    for (auto it = supernodes_.rbegin(); it != supernodes_.rend(); ++it) {
        const Supernode& s = *it;
        const ColumnBlock block = values_of(s);
        auto own = y.segment(s.first_column, s.columns);
        const int below = s.rows_below();
        if (below > 0) {
            gathered_.resize(below);
            const int* rows = rows_below(s);
            for (int k = 0; k < below; ++k) gathered_[k] = y[rows[k]];
            own.noalias() -= block.bottomRows(below).transpose() * gathered_;
        }
        block.topRows(s.columns).triangularView<Eigen::Lower>().transpose().solveInPlace(own);
    }
    z.resize(n);
    for (int k = 0; k < n; ++k) z[permutation_[k]] = y[k];
}

}  // namespace ccbn
