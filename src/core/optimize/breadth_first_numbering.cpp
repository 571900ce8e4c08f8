#include "optimize/breadth_first_numbering.h"
#include "util/sparse_columns.h"

#include <algorithm>
#include <numeric>

namespace ccbn {

using SparseMatrix = Eigen::SparseMatrix<double>;

Eigen::VectorXd NodeNumbering::to_new(const Eigen::VectorXd& v) const {
    Eigen::VectorXd out(v.size());
    for (Eigen::Index k = 0; k < v.size(); ++k) out[k] = v[old_of_new[k]];
    return out;
}

Eigen::VectorXd NodeNumbering::to_old(const Eigen::VectorXd& v) const {
    Eigen::VectorXd out(v.size());
    for (Eigen::Index k = 0; k < v.size(); ++k) out[old_of_new[k]] = v[k];
    return out;
}

NodeNumbering composed(const NodeNumbering& first, const NodeNumbering& second) {
    const std::size_t n = first.new_of_old.size();
    NodeNumbering both;
    both.new_of_old.resize(n);
    both.old_of_new.resize(n);
    for (std::size_t i = 0; i < n; ++i) both.new_of_old[i] = second.new_of_old[first.new_of_old[i]];
    for (std::size_t k = 0; k < n; ++k) both.old_of_new[k] = first.old_of_new[second.old_of_new[k]];
    return both;
}

NodeNumbering breadth_first_numbering(const SparseMatrix& A) {
    const int n = static_cast<int>(A.rows());
    NodeNumbering numbering;
    numbering.new_of_old.assign(n, -1);
    std::vector<int>& queue = numbering.old_of_new;  // the search's queue is the order itself
    queue.reserve(n);
    for (int root = 0; root < n; ++root) {
        if (numbering.new_of_old[root] >= 0) continue;
        numbering.new_of_old[root] = static_cast<int>(queue.size());
        queue.push_back(root);
        for (std::size_t head = queue.size() - 1; head < queue.size(); ++head)
            for (SparseMatrix::InnerIterator it(A, queue[head]); it; ++it) {
                const int j = static_cast<int>(it.row());
                if (numbering.new_of_old[j] >= 0) continue;
                numbering.new_of_old[j] = static_cast<int>(queue.size());
                queue.push_back(j);
            }
    }
    return numbering;
}

SparseMatrix renumbered_lower_triangle(const SparseMatrix& A, const NodeNumbering& numbering) {
    const int n = static_cast<int>(A.rows());
    const std::vector<int>& to_new = numbering.new_of_old;
    // Each entry of A's lower triangle lands in the column of its smaller new index.
    std::vector<int> count(n, 0);
    for (int c = 0; c < n; ++c)
        for (SparseMatrix::InnerIterator it(A, c); it; ++it)
            if (it.row() >= c) ++count[std::min(to_new[it.row()], to_new[c])];
    SparseMatrix lower(n, n);
    lower.resizeNonZeros(std::accumulate(count.begin(), count.end(), Eigen::Index(0)));
    int* start = lower.outerIndexPtr();
    start[0] = 0;
    for (int c = 0; c < n; ++c) start[c + 1] = start[c] + count[c];
    std::vector<int> next(start, start + n);
    int* row = lower.innerIndexPtr();
    double* value = lower.valuePtr();
    for (int c = 0; c < n; ++c)
        for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
            if (it.row() < c) continue;
            const int a = to_new[it.row()], b = to_new[c];
            const int k = next[std::min(a, b)]++;
            row[k] = std::max(a, b), value[k] = it.value();
        }
    sort_rows_in_columns(lower);
    return lower;
}

}  // namespace ccbn
