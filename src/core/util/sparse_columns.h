#pragma once
// CHOLMOD wants each column's rows in increasing order. The weight phase's
// matrices are written column by column in whatever order their entries
// come, with a handful of rows per column, so an insertion sort is enough.
#include <Eigen/SparseCore>
#include <utility>

namespace ccbn {

/// Sorts the rows (with their values) within each column of a compressed matrix.
inline void sort_rows_in_columns(Eigen::SparseMatrix<double>& A) {
    const int* start = A.outerIndexPtr();
    int* row = A.innerIndexPtr();
    double* value = A.valuePtr();
    for (Eigen::Index c = 0; c < A.outerSize(); ++c)
        for (int k = start[c] + 1; k < start[c + 1]; ++k)
            for (int m = k; m > start[c] && row[m - 1] > row[m]; --m)
                std::swap(row[m - 1], row[m]), std::swap(value[m - 1], value[m]);
}

}  // namespace ccbn
