#include "util/symmetric_product.h"

#include <tbb/parallel_for.h>

namespace ccbn {

Eigen::VectorXd symmetric_product(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& x) {
    if (!A.isCompressed()) return A * x;
    Eigen::VectorXd y(A.cols());
    const int* start = A.outerIndexPtr();
    const int* row = A.innerIndexPtr();
    const double* value = A.valuePtr();
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, A.cols(), 4096), [&](const auto& columns) {
        for (Eigen::Index c = columns.begin(); c < columns.end(); ++c) {
            double sum = 0;
            for (int k = start[c]; k < start[c + 1]; ++k) sum += value[k] * x[row[k]];
            y[c] = sum;
        }
    });
    return y;
}

}  // namespace ccbn
