#include "optimize/level_set_split.h"

#include <vector>

namespace ccbn {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// The levels of A's nodes (distances in edges from root; -1 where the
/// search does not reach), and in `order` the nodes as it reaches them.
std::vector<int> breadth_first_levels(const SparseMatrix& A, int root, std::vector<int>& order) {
    std::vector<int> level(A.rows(), -1);
    order.assign(1, root);
    level[root] = 0;
    for (std::size_t head = 0; head < order.size(); ++head)
        for (SparseMatrix::InnerIterator it(A, order[head]); it; ++it) {
            const int j = static_cast<int>(it.row());
            if (level[j] >= 0) continue;
            level[j] = level[order[head]] + 1;
            order.push_back(j);
        }
    return level;
}

}  // namespace

std::optional<LevelSetSplit> level_set_split(const SparseMatrix& A, int largest_separator) {
    const int n = static_cast<int>(A.rows());
    if (n < 3) return std::nullopt;
    std::vector<int> order;
    breadth_first_levels(A, 0, order);
    if (static_cast<int>(order.size()) < n) return std::nullopt;
    const std::vector<int> level = breadth_first_levels(A, order.back(), order);

    std::vector<int> size_of_level(level[order.back()] + 1, 0);
    for (int l : level) ++size_of_level[l];
    const double least_half = LevelSetSplit::kLeastHalf * n;
    int cut = -1, before_cut = 0;
    for (int l = 0, before = 0; l < static_cast<int>(size_of_level.size()); before += size_of_level[l++]) {
        const int after = n - before - size_of_level[l];
        if (before < least_half || after < least_half || size_of_level[l] > largest_separator) continue;
        if (cut < 0 || size_of_level[l] < size_of_level[cut]) cut = l, before_cut = before;
    }
    if (cut < 0) return std::nullopt;

    LevelSetSplit split;
    split.first = before_cut;
    split.separator = size_of_level[cut];
    split.second = n - before_cut - split.separator;
    NodeNumbering& numbering = split.numbering;
    numbering.new_of_old.assign(n, -1);
    numbering.old_of_new.reserve(n);
    auto take = [&](auto in_part) {
        for (int i : order)
            if (in_part(level[i])) {
                numbering.new_of_old[i] = static_cast<int>(numbering.old_of_new.size());
                numbering.old_of_new.push_back(i);
            }
    };
    take([cut](int l) { return l < cut; });
    take([cut](int l) { return l > cut; });
    take([cut](int l) { return l == cut; });
    return split;
}

}  // namespace ccbn
