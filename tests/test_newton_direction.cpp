// The weight phase's Laplacian, written straight into CHOLMOD's column
// format, against its definition from the diagram's neighbour pairs.
#include <gtest/gtest.h>

#include <random>

#include "optimize/breadth_first_numbering.h"
#include "optimize/newton_direction.h"
#include "rpd/restricted_power_diagram.h"
#include "sampling/random_surface_points.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

TEST(WeightLaplacian, IsTheNeighbourPairsLaplacianInSortedColumns) {
    const SurfaceMesh mesh = test::icosphere(3);
    const int n = 400;
    const std::vector<Vec3> x = random_surface_points(mesh, n, 5);
    std::vector<double> w(n);
    std::mt19937 engine(3);
    std::uniform_real_distribution<double> u(-1, 1);
    const double cell = surface_area(mesh) / n;
    for (double& wi : w) wi = 0.5 * cell * u(engine);
    const RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, x, w);
    ASSERT_GT(rpd.neighbours.size(), static_cast<size_t>(n));

    const double shift = 1e-3;
    const Eigen::SparseMatrix<double> L = weight_laplacian(rpd, shift);
    ASSERT_TRUE(L.isCompressed());
    ASSERT_EQ(L.nonZeros(), static_cast<Eigen::Index>(2 * rpd.neighbours.size() + n));
    for (int c = 0; c < n; ++c)
        for (int k = L.outerIndexPtr()[c] + 1; k < L.outerIndexPtr()[c + 1]; ++k)
            ASSERT_LT(L.innerIndexPtr()[k - 1], L.innerIndexPtr()[k]) << "column " << c << " not sorted";
    EXPECT_EQ((L - Eigen::SparseMatrix<double>(L.transpose())).norm(), 0.0);

    // (L v)_i = shift v_i + sum over pairs {i, j} of H_ij (v_i - v_j).
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = u(engine);
    Eigen::VectorXd reference = shift * v;
    for (const NeighbourPair& p : rpd.neighbours) {
        reference[p.i] += p.hessian * (v[p.i] - v[p.j]);
        reference[p.j] += p.hessian * (v[p.j] - v[p.i]);
    }
    EXPECT_LT((L * v - reference).norm(), 1e-12 * reference.norm());

    // Built in a numbering (the factor's, in a weight phase): the same
    // products with every node renumbered, and sorted columns still.
    const NodeNumbering numbering = breadth_first_numbering(L);
    const Eigen::SparseMatrix<double> renumbered = weight_laplacian(rpd, shift, &numbering);
    ASSERT_EQ(renumbered.nonZeros(), L.nonZeros());
    for (int c = 0; c < n; ++c)
        for (int k = renumbered.outerIndexPtr()[c] + 1; k < renumbered.outerIndexPtr()[c + 1]; ++k)
            ASSERT_LT(renumbered.innerIndexPtr()[k - 1], renumbered.innerIndexPtr()[k]) << "column " << c;
    EXPECT_LT((numbering.to_old(renumbered * numbering.to_new(v)) - reference).norm(), 1e-12 * reference.norm());
}

}  // namespace
}  // namespace ccbn
