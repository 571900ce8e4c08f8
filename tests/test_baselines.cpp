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
#include "sampling/farthest_point_optimization.h"
#include "sampling/maximal_poisson_disk.h"
#include "sampling/sampling_method.h"
#include "spatial/point_tree.h"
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
    for (SamplingMethod m : {SamplingMethod::Random, SamplingMethod::Poisson, SamplingMethod::Cvt, SamplingMethod::CapCvt,
                             SamplingMethod::Fpo, SamplingMethod::Mps}) {
        const BaselineRun run = baseline_points(mesh, m, 137, 5, params);
        // MPS bisects its radius for the count; it says so when it cannot hit it.
        if (m == SamplingMethod::Mps && !run.note.empty()) {
            EXPECT_NEAR(double(run.points.size()), 137, 2) << run.note;
        } else {
            ASSERT_EQ(run.points.size(), 137u) << to_string(m);
        }
        for (const Vec3& p : run.points) EXPECT_LT((projector.closest(p).position - p).norm(), 1e-9) << to_string(m);
        EXPECT_EQ(run.points, baseline_points(mesh, m, 137, 5, params).points) << to_string(m) << " is not deterministic";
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

namespace ccbn {
namespace {

TEST(MaximalPoissonDisk, NoDiskHoldsALaterSampleAndTheDisksCoverTheSurface) {
    SurfaceMesh mesh = test::icosphere(3);
    test::randomize_density(mesh, 7);  // disks of varying radius
    const std::vector<DiskSample> samples = maximal_poisson_disk(mesh, 0.12, 4);
    ASSERT_GT(samples.size(), 200u);
    for (size_t i = 0; i < samples.size(); ++i)
        for (size_t j = i + 1; j < samples.size(); ++j)
            ASSERT_GE((samples[j].position - samples[i].position).norm(), samples[i].radius) << i << " " << j;
    // Maximal: a dense probe of the surface finds every point in some disk.
    std::vector<Vec3> probes = random_surface_points(mesh, 50000, 11);
    probes.insert(probes.end(), mesh.positions.begin(), mesh.positions.end());
    std::vector<Vec3> centres;
    double largest = 0;
    for (const DiskSample& s : samples) centres.push_back(s.position), largest = std::max(largest, s.radius);
    const PointTree tree(centres);
    for (const Vec3& p : probes) {
        bool covered = false;
        for (const auto& [i, squared] : tree.within(p, largest))
            covered = covered || std::sqrt(squared) <= samples[i].radius * (1 + 1e-6);
        ASSERT_TRUE(covered) << "a point at " << p.transpose() << " is in no disk";
    }
}

TEST(MaximalPoissonDisk, TheRadiusSearchComesCloseToTheCount) {
    const SurfaceMesh sphere = test::icosphere(4);
    const MpsCount mps = maximal_poisson_disk_count(sphere, 1000, 2);
    EXPECT_NEAR(double(mps.samples.size()), 1000, 5) << mps.runs << " runs, r0 " << mps.r0;
    EXPECT_LE(mps.runs, 24);
}

TEST(FarthestPointOptimization, TheSmallestDistanceOnlyGrowsAndEndsAboveEightTenths) {
    const SurfaceMesh sphere = test::icosphere(4);
    const int n = 1000;
    const FpoResult fpo = farthest_point_optimization(sphere, random_surface_points(sphere, n, 6));
    ASSERT_GE(fpo.min_distance.size(), 3u);
    for (size_t k = 1; k < fpo.min_distance.size(); ++k)
        EXPECT_GE(fpo.min_distance[k], fpo.min_distance[k - 1] * (1 - 1e-12)) << "sweep " << k;
    const double d_hex = hexagonal_spacing(surface_area(sphere), n);
    EXPECT_LT(fpo.min_distance.front(), 0.2 * d_hex);  // random points start close together
    EXPECT_GT(fpo.min_distance.back(), 0.8 * d_hex);
    SurfaceProjector projector(sphere);
    for (const Vec3& p : fpo.points) EXPECT_LT((projector.closest(p).position - p).norm(), 1e-9);
}

}  // namespace
}  // namespace ccbn
