// Adaptive densities against shapes with known answers: a sphere of radius
// r has lfs = r and (k1^2 + k2^2)/2 = 1/r^2; a torus of tube radius r has lfs = r.
#include <gtest/gtest.h>

#include <algorithm>

#include "density/density_field.h"
#include "density/local_feature_size.h"
#include "optimize/capacity_optimizer.h"
#include "test_meshes.h"
#include "util/errors.h"

namespace ccbn {
namespace {

SurfaceMesh scaled(SurfaceMesh mesh, double s) {
    for (Vec3& p : mesh.positions) p *= s;
    return mesh;
}

TEST(LocalFeatureSize, IsTheRadiusOnASphere) {
    SurfaceMesh sphere = scaled(test::icosphere(4), 2.0);
    for (double lfs : local_feature_size(sphere)) EXPECT_NEAR(lfs, 2.0, 0.01);
}

TEST(LocalFeatureSize, IsTheTubeRadiusOnATorus) {
    // The medial axis of the solid torus is its centre circle (distance r);
    // the outer medial axis (the z axis) is R - r = 1.5 away at the closest.
    for (double jitter : {0.2, 0.0}) {  // 0: an exact grid, whose cyclic quads make flat Delaunay cells
        SurfaceMesh torus = test::torus(2.0, 0.5, 160, 40, jitter);
        for (double l : local_feature_size(torus)) EXPECT_NEAR(l, 0.5, 0.01) << "jitter " << jitter;
    }
}

TEST(SquaredCurvature, IsOneOverRadiusSquaredOnASphere) {
    SurfaceMesh sphere = scaled(test::icosphere(4), 2.0);
    // The 12 valence-5 vertices of the icosphere carry a discretization error
    // (about 50%); every other vertex is within 4%.
    std::vector<double> k = squared_curvature(sphere);
    std::sort(k.begin(), k.end());
    EXPECT_NEAR(k[k.size() / 100], 0.25, 0.01);
    EXPECT_NEAR(k[k.size() - 13], 0.25, 0.01);
    EXPECT_LT(k.back(), 0.4);
}

TEST(DensityField, AdaptiveDensitiesAreBoundedAndHaveMeanOne) {
    SurfaceMesh torus = test::torus(2.0, 0.3, 120, 30);  // lfs 0.3 on the tube, curvature varies
    for (const char* mode : {"curvature:20", "lfs:20"}) {
        SurfaceMesh m = torus;
        apply_density(m, parse_density_spec(mode));
        auto [lo, hi] = std::minmax_element(m.density.begin(), m.density.end());
        EXPECT_LE(*hi / *lo, 20 * (1 + 1e-12)) << mode;
        EXPECT_NEAR(density_integral(m) / surface_area(m), 1.0, 1e-12) << mode;
    }
    // On the torus k1 = 1/r and k2 = cos(b) / (R + r cos(b)): the inner equator
    // has (1/r^2 + 1/(R - r)^2) / (1/r^2 + 1/(R + r)^2) = 1.0139 times the outer's density.
    SurfaceMesh m = test::torus(2.0, 0.3, 240, 60, 0.0);
    std::vector<double> k = squared_curvature(m);
    int inner = 0, outer = 0;
    auto radial = [&](int v) { return std::hypot(m.positions[v].x(), m.positions[v].y()); };
    for (int v = 0; v < m.vertex_count(); ++v) {
        if (radial(v) < radial(inner)) inner = v;
        if (radial(v) > radial(outer)) outer = v;
    }
    EXPECT_NEAR(k[inner] / k[outer], (1 / 0.09 + 1 / (1.7 * 1.7)) / (1 / 0.09 + 1 / (2.3 * 2.3)), 0.01);
    EXPECT_NEAR(k[outer], (1 / 0.09 + 1 / (2.3 * 2.3)) / 2, 0.02 * k[outer]);
}

TEST(DensityField, SpecsParseOrFailClearly) {
    EXPECT_EQ(parse_density_spec("").mode, DensityMode::AsLoaded);
    EXPECT_EQ(parse_density_spec("uniform").mode, DensityMode::Uniform);
    EXPECT_EQ(parse_density_spec("lfs").ratio, 100);
    EXPECT_EQ(parse_density_spec("curvature:30").ratio, 30);
    EXPECT_EQ(parse_density_spec("my_density.txt").mode, DensityMode::File);
    EXPECT_THROW(parse_density_spec("lfs:0.5"), InputError);
    EXPECT_THROW(parse_density_spec("lfs:x"), InputError);
}

TEST(DensityField, CapacityToleranceHoldsWithAnAdaptiveDensity) {
    SurfaceMesh torus = test::torus(2.0, 0.3, 90, 24);
    apply_density(torus, parse_density_spec("curvature:10"));
    OptimizerSetup setup;
    setup.n = 400;
    CapacityOptimizer optimizer(torus, setup);
    while (optimizer.step()) {
    }
    ASSERT_TRUE(optimizer.state().converged) << optimizer.state().message;
    RestrictedPowerDiagram check = compute_restricted_power_diagram(torus, optimizer.points(), optimizer.weights());
    const double target = density_integral(torus) / 400;
    for (double m : check.capacity) EXPECT_NEAR(m, target, 1e-5 * target);
}

}  // namespace
}  // namespace ccbn
