#pragma once
// The product of a symmetric sparse matrix stored whole with a vector, over
// its columns in parallel: (A x)_i is column i's dot product with x. CG on
// the weight Laplacian computes one such product an iteration, and at a
// million sites Eigen's, on one core, was most of an iteration's time
// outside the preconditioner.
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace ccbn {

/// A x, for A symmetric with both triangles stored (compressed, column-major).
/// Each entry is summed in its column's order whatever the threads, so the
/// result is the same for any thread count.
Eigen::VectorXd symmetric_product(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& x);

}  // namespace ccbn
