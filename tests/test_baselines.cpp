// The baseline samplers of `ccbn sample --method` (paper Section 5): exact
// point counts on the surface, the CapCVT gradient against finite
// differences, and each method doing what it is for.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "analysis/capacity_statistics.h"
#include "analysis/spacing_statistics.h"
#include "optimize/variational_sampler.h"
#include "rpd/restricted_power_diagram.h"
#include "sampling/random_surface_points.h"
#include "sampling/sample_elimination.h"
#include "sampling/sampling_method.h"
#include "spatial/surface_projector.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

double energy_of(const SurfaceMesh& mesh, const std::vector<Vec3>& x, double lambda) {
    RestrictedPowerDiagram v = compute_restricted_power_diagram(mesh, x, std::vector<double>(x.size(), 0.0));
    return variational_energy(v, x, lambda, surface_area(mesh), density_integral(mesh)).value;
}

TEST(VariationalEnergy, CapCvtGradientMatchesFiniteDifferences) {
    SurfaceMesh mesh = test::icosphere(3);
    test::randomize_density(mesh, 4);
    std::vector<Vec3> x = random_surface_points(mesh, 30, 8);
    const double lambda = 50;
    RestrictedPowerDiagram v = compute_restricted_power_diagram(mesh, x, std::vector<double>(30, 0.0));
    VariationalEnergy e = variational_energy(v, x, lambda, surface_area(mesh), density_integral(mesh));
    const double h = 1e-6;
    for (int i = 0; i < 30; i += 3)
        for (int axis = 0; axis < 3; ++axis) {
            std::vector<Vec3> plus = x, minus = x;
            plus[i][axis] += h;
            minus[i][axis] -= h;
            double fd = (energy_of(mesh, plus, lambda) - energy_of(mesh, minus, lambda)) / (2 * h);
            double g = e.gradient[3 * i + axis];
            EXPECT_NEAR(fd, g, 1e-7 + 1e-5 * e.gradient.segment<3>(3 * i).norm()) << "point " << i << " axis " << axis;
        }
}

TEST(Baselines, EachMethodGivesExactlyNPointsOnTheSurface) {
    SurfaceMesh mesh = test::bumpy_grid(12);
    test::randomize_density(mesh, 3);
    SurfaceProjector projector(mesh);
    BaselineParams params;
    params.variational_iterations = 10;
    for (SamplingMethod m : {SamplingMethod::Random, SamplingMethod::Poisson, SamplingMethod::Cvt, SamplingMethod::CapCvt}) {
        std::vector<Vec3> points = baseline_points(mesh, m, 137, 5, params);
        ASSERT_EQ(points.size(), 137u) << to_string(m);
        for (const Vec3& p : points) EXPECT_LT((projector.closest(p).position - p).norm(), 1e-9) << to_string(m);
        EXPECT_EQ(points, baseline_points(mesh, m, 137, 5, params)) << to_string(m) << " is not deterministic";
    }
}

TEST(Baselines, PoissonDiskPointsKeepTheirDistance) {
    // Random points come arbitrarily close; sample elimination keeps a
    // minimum distance near the disk packing's (Yuksel reports ~0.75 d_hex).
    SurfaceMesh mesh = test::icosphere(4);
    const double area = surface_area(mesh);
    SpacingStatistics random = spacing_statistics(random_surface_points(mesh, 2000, 3), area);
    SpacingStatistics poisson = spacing_statistics(poisson_disk_points(mesh, 2000, 3), area);
    EXPECT_LT(random.min_relative, 0.2);
    EXPECT_GT(poisson.min_relative, 0.6);
    EXPECT_GT(poisson.mean_relative, 0.75);
    EXPECT_GT(poisson.mean_relative, random.mean_relative + 0.2);
    std::cout << "min/mean nearest distance / d_hex: random " << random.min_relative << " " << random.mean_relative
              << ", poisson " << poisson.min_relative << " " << poisson.mean_relative << "\n";
}

TEST(Baselines, CvtLowersItsEnergyAndCapCvtEvensTheCapacities) {
    SurfaceMesh mesh = test::icosphere(3);
    test::randomize_density(mesh, 6);
    std::vector<Vec3> start = random_surface_points(mesh, 200, 2);
    VariationalParams cvt_params;
    cvt_params.iterations = 30;
    VariationalResult cvt = optimize_variational(mesh, start, cvt_params);
    for (size_t k = 1; k < cvt.energy.size(); ++k) EXPECT_LE(cvt.energy[k], cvt.energy[k - 1]);
    EXPECT_LT(cvt.energy.back(), 0.7 * cvt.energy.front());

    VariationalParams cap_params = cvt_params;
    cap_params.capacity_weight = 50;
    VariationalResult capcvt = optimize_variational(mesh, start, cap_params);
    auto std_of = [&](const std::vector<Vec3>& x) {
        auto v = compute_restricted_power_diagram(mesh, x, std::vector<double>(x.size(), 0.0));
        return capacity_statistics(v.capacity, density_integral(mesh)).relative_std;
    };
    EXPECT_LT(std_of(capcvt.points), 0.7 * std_of(cvt.points));
}

}  // namespace
}  // namespace ccbn
