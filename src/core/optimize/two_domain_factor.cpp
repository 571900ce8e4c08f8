#include "optimize/two_domain_factor.h"

#include <dlfcn.h>
#include <tbb/parallel_invoke.h>

#include <Eigen/CholmodSupport>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include "util/stopwatch.h"

extern "C" {
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha, const double* a,
            const int* lda, const double* beta, double* c, const int* ldc);
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
}

namespace ccbn {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// OpenBLAS's threads, set to one while two factorizations call it at once:
/// with its own threads each fights the other (1M-node grid, each half took
/// 6.2-6.7 s beside the other against 2.65 s alone). The setting is the
/// process's: the first of several at once sets it, the last restores it.
/// Nothing when the BLAS behind LAPACK is not OpenBLAS.
class OneBlasThread {
public:
    OneBlasThread() {
        Setting& blas = setting();
        if (!blas.get || !blas.set) return;
        std::lock_guard<std::mutex> lock(blas.mutex);
        if (blas.holders++ == 0) blas.saved = blas.get(), blas.set(1);
    }
    ~OneBlasThread() {
        Setting& blas = setting();
        if (!blas.get || !blas.set) return;
        std::lock_guard<std::mutex> lock(blas.mutex);
        if (--blas.holders == 0) blas.set(blas.saved);
    }
    OneBlasThread(const OneBlasThread&) = delete;
    OneBlasThread& operator=(const OneBlasThread&) = delete;

private:
    struct Setting {
        int (*get)() = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
        void (*set)(int) = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
        std::mutex mutex;
        int holders = 0, saved = 1;
    };
    static Setting& setting() {
        static Setting blas;
        return blas;
    }
};

/// [A E; E' D] for the half [offset, offset + size) of L, lower triangle:
/// D_s = the sum of |E_js| over the half's nodes j, plus a thousandth of
/// L_ss, so that the matrix is diagonally dominant and definite. Nothing if
/// an edge leaves the half other than to the separator.
std::optional<SparseMatrix> half_matrix(const SparseMatrix& L, int offset, int size, int separator_offset,
                                        Eigen::VectorXd& diagonal) {
    const int separator = static_cast<int>(L.rows()) - separator_offset;
    SparseMatrix M(size + separator, size + separator);
    std::vector<int> count(size + separator, 1);
    for (int c = offset; c < offset + size; ++c)
        count[c - offset] = static_cast<int>(L.outerIndexPtr()[c + 1] - L.outerIndexPtr()[c]);
    M.reserve(count);
    diagonal = Eigen::VectorXd::Zero(separator);
    for (int c = offset; c < offset + size; ++c)
        for (SparseMatrix::InnerIterator it(L, c); it; ++it) {
            const int r = static_cast<int>(it.row());
            if (r < c) continue;
            if (r < offset + size) {
                M.insert(r - offset, c - offset) = it.value();
            } else if (r >= separator_offset) {
                M.insert(size + r - separator_offset, c - offset) = it.value();
                diagonal[r - separator_offset] += std::abs(it.value());
            } else {
                return std::nullopt;
            }
        }
    for (int s = 0; s < separator; ++s) {
        diagonal[s] += 1e-3 * L.coeff(separator_offset + s, separator_offset + s);
        M.insert(size + s, size + s) = diagonal[s];
    }
    M.makeCompressed();
    return M;
}

/// M with explicit zeros that fill its separator's block, the last rows and
/// columns from `size` on: that block fills in the factorization anyway, and
/// dense from the start it is one supernode, factorized with large BLAS
/// calls. Left to fill in, it made many small ones (on the bunny at 1M
/// sites, a half of 14 Gflop took 4.8 s against 2.2 s for another).
SparseMatrix with_dense_separator_block(const SparseMatrix& M, int size) {
    const int n = static_cast<int>(M.rows());
    SparseMatrix dense(n, n);
    std::vector<int> count(n);
    for (int c = 0; c < n; ++c)
        count[c] = c < size ? static_cast<int>(M.outerIndexPtr()[c + 1] - M.outerIndexPtr()[c]) : n - c;
    dense.reserve(count);
    for (int c = 0; c < size; ++c)
        for (SparseMatrix::InnerIterator it(M, c); it; ++it) dense.insert(it.row(), c) = it.value();
    for (int c = size; c < n; ++c) {
        dense.insert(c, c) = M.coeff(c, c);
        for (int r = c + 1; r < n; ++r) dense.insert(r, c) = 0;
    }
    dense.makeCompressed();
    return dense;
}

/// The half's nodes ordered by CAMD knowing that the separator's come after
/// them, then postordered (each subtree of the elimination tree together,
/// for large supernodes); the separator's last, in their own order.
/// CHOLMOD's own postorder would do, but it can mix the separator into a
/// half in several pieces (it did so for one of the two halves at 1M sites
/// on the bunny). Empty if CHOLMOD fails.
std::vector<int> half_ordering(cholmod_sparse& M, int size, cholmod_common& common) {
    const int n = static_cast<int>(M.nrow);
    std::vector<int> constraint(n, 0), camd(n);
    std::fill(constraint.begin() + size, constraint.end(), 1);
    if (!cholmod_camd(&M, nullptr, 0, constraint.data(), camd.data(), &common)) return {};
    std::vector<int> given;
    given.reserve(n);
    for (int i : camd)
        if (i < size) given.push_back(i);
    for (int i = size; i < n; ++i) given.push_back(i);
    // The separator's nodes, numbered last, are in no subtree of a half's
    // node: its subtrees stay together when they are taken out.
    std::vector<int> parent(n), post(n), column_count(n), first(n), level(n);
    if (!cholmod_analyze_ordering(&M, CHOLMOD_GIVEN, given.data(), nullptr, 0, parent.data(), post.data(),
                                  column_count.data(), first.data(), level.data(), &common))
        return {};
    std::vector<int> order;
    order.reserve(n);
    for (int k : post)
        if (given[k] < size) order.push_back(given[k]);
    for (int i = size; i < n; ++i) order.push_back(i);
    return order;
}

/// The separator's block of a supernodal factor whose last `separator`
/// columns are the separator's, dense, lower triangle.
Eigen::MatrixXd separator_block(const cholmod_factor& F, int separator) {
    const int first = static_cast<int>(F.n) - separator;
    Eigen::MatrixXd block = Eigen::MatrixXd::Zero(separator, separator);
    const int* super = static_cast<const int*>(F.super);
    const int* pi = static_cast<const int*>(F.pi);
    const int* px = static_cast<const int*>(F.px);
    const int* rows = static_cast<const int*>(F.s);
    const double* x = static_cast<const double*>(F.x);
    for (size_t k = 0; k < F.nsuper; ++k) {
        const int row_count = pi[k + 1] - pi[k];
        for (int c = std::max(super[k], first); c < super[k + 1]; ++c) {
            const int local = c - super[k];
            for (int r = local; r < row_count; ++r)
                block(rows[pi[k] + r] - first, c - first) = x[px[k] + static_cast<std::int64_t>(local) * row_count + r];
        }
    }
    return block;
}

/// One half's factorization: its single-precision copy, the separator's
/// block of the factor in double and the separator's diagonal it was made
/// with; no copy if it failed.
struct HalfFactorization {
    std::optional<SinglePrecisionFactor> factor;
    Eigen::MatrixXd separator_block;
    Eigen::VectorXd separator_diagonal;
    double analysis_seconds = 0, entries = 0, flops = 0;
};

HalfFactorization factorize_half(const SparseMatrix& L, int offset, int size, int separator_offset) {
    HalfFactorization half;
    const auto start = Clock::now();
    const std::optional<SparseMatrix> sparse = half_matrix(L, offset, size, separator_offset, half.separator_diagonal);
    if (!sparse) return half;
    SparseMatrix M = with_dense_separator_block(*sparse, size);
    cholmod_common common;
    cholmod_start(&common);
    common.print = 0;  // a failure is reported by the copy missing
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_GIVEN;
    common.postorder = false;  // half_ordering's postorder keeps the separator last
    common.supernodal = CHOLMOD_SUPERNODAL;
    // CAMD orders the matrix without the dense block's zeros, which only
    // slowed it down (analysis at 1M: 2.3 s against 1.8 s for the two).
    cholmod_sparse sparse_view = Eigen::viewAsCholmod(const_cast<SparseMatrix&>(*sparse));
    sparse_view.stype = -1;
    std::vector<int> order = half_ordering(sparse_view, size, common);
    cholmod_sparse view = Eigen::viewAsCholmod(M);
    view.stype = -1;
    cholmod_factor* F = order.empty() ? nullptr : cholmod_analyze_p(&view, order.data(), nullptr, 0, &common);
    half.analysis_seconds = seconds_since(start);
    if (F && cholmod_factorize(&view, F, &common) && common.status == CHOLMOD_OK && F->minor == F->n && F->is_super) {
        const int* perm = static_cast<const int*>(F->Perm);
        bool separator_last = true;
        for (int k = size; k < static_cast<int>(F->n); ++k) separator_last = separator_last && perm[k] == k;
        if (separator_last) {
            half.separator_block = separator_block(*F, static_cast<int>(F->n) - size);
            half.factor = SinglePrecisionFactor::copy_of(*F);
            half.entries = common.lnz;
            half.flops = common.fl;
        }
    }
    cholmod_free_factor(&F, &common);
    cholmod_finish(&common);
    return half;
}

}  // namespace

std::optional<TwoDomainFactor> TwoDomainFactor::factorize(const SparseMatrix& L, int first, int second, Cost& cost) {
    const int separator_offset = first + second;
    const int separator = static_cast<int>(L.rows()) - separator_offset;
    if (first <= 0 || second <= 0 || separator <= 0) return std::nullopt;
    HalfFactorization a, b;
    {
        OneBlasThread one_thread;
        tbb::parallel_invoke([&] { a = factorize_half(L, 0, first, separator_offset); },
                             [&] { b = factorize_half(L, first, second, separator_offset); });
    }
    cost.analysis_seconds = std::max(a.analysis_seconds, b.analysis_seconds);
    if (!a.factor || !b.factor) return std::nullopt;

    // S = C - (D_A - G_A G_A') - (D_B - G_B G_B'), then its Cholesky factor.
    Eigen::MatrixXd schur = Eigen::MatrixXd::Zero(separator, separator);
    for (int c = separator_offset; c < L.cols(); ++c)
        for (SparseMatrix::InnerIterator it(L, c); it; ++it)
            if (it.row() >= c) schur(it.row() - separator_offset, c - separator_offset) = it.value();
    schur.diagonal() -= a.separator_diagonal + b.separator_diagonal;
    const double one = 1;
    for (const HalfFactorization* half : {&a, &b})
        dsyrk_("L", "N", &separator, &separator, &one, half->separator_block.data(), &separator, &one, schur.data(),
               &separator);
    int info = 0;
    dpotrf_("L", &separator, schur.data(), &separator, &info);
    if (info != 0) return std::nullopt;

    TwoDomainFactor factor;
    factor.first_ = {std::move(*a.factor), 0, first, Eigen::VectorXf(first + separator)};
    factor.second_ = {std::move(*b.factor), first, second, Eigen::VectorXf(second + separator)};
    factor.separator_offset_ = separator_offset;
    factor.schur_factor_ = schur.triangularView<Eigen::Lower>().toDenseMatrix().cast<float>();
    const double s = separator;
    cost.factor_entries = a.entries + b.entries + s * (s + 1) / 2;
    cost.factor_flops = a.flops + b.flops + 2 * s * s * s + s * s * s / 3;  // and two syrk, one potrf
    return factor;
}

// The separator's rows start at 0: after the forward substitution they hold
// minus the half's part of the separator's right-hand side, -G' y_half.
void TwoDomainFactor::Half::forward(const Eigen::VectorXd& r) const {
    const std::vector<int>& perm = factor.permutation();
    for (size_t k = 0; k < perm.size(); ++k) work[k] = perm[k] < size ? static_cast<float>(r[offset + perm[k]]) : 0.f;
    factor.forward_substitution(work, size);
}

void TwoDomainFactor::Half::backward(const Eigen::VectorXf& separator_values, Eigen::VectorXd& z) const {
    work.tail(separator_values.size()) = separator_values;
    factor.backward_substitution(work, size);
    const std::vector<int>& perm = factor.permutation();
    for (int k = 0; k < size; ++k) z[offset + perm[k]] = work[k];
}

void TwoDomainFactor::solve(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
    const Eigen::Index separator = r.size() - separator_offset_;
    tbb::parallel_invoke([&] { first_.forward(r); }, [&] { second_.forward(r); });
    Eigen::VectorXf y = r.tail(separator).cast<float>() + first_.work.tail(separator) + second_.work.tail(separator);
    schur_factor_.triangularView<Eigen::Lower>().solveInPlace(y);
    schur_factor_.triangularView<Eigen::Lower>().transpose().solveInPlace(y);
    z.resize(r.size());
    tbb::parallel_invoke([&] { first_.backward(y, z); }, [&] { second_.backward(y, z); });
    z.tail(separator) = y.cast<double>();
}

}  // namespace ccbn
