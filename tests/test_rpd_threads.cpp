// Thread-count independence of the restricted power diagram (run under TSan).
#include <gtest/gtest.h>

#include <random>
#include <tbb/global_control.h>

#include "rpd/restricted_power_diagram.h"
#include "sampling/random_surface_points.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

TEST(RestrictedPowerDiagram, SameResultForAnyThreadCount) {
    SurfaceMesh mesh = test::icosphere(4);
    std::vector<Vec3> x = random_surface_points(mesh, 800, 17);
    std::vector<double> w(x.size());
    std::mt19937 engine(5);
    for (double& wi : w) wi = std::uniform_real_distribution<double>(-0.003, 0.003)(engine);
    RestrictedPowerDiagram serial, parallel;
    {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        serial = compute_restricted_power_diagram(mesh, x, w);
    }
    {
        tbb::global_control many(tbb::global_control::max_allowed_parallelism, 4);
        parallel = compute_restricted_power_diagram(mesh, x, w);
    }
    for (size_t i = 0; i < x.size(); ++i) {
        EXPECT_EQ(serial.capacity[i], parallel.capacity[i]);
        EXPECT_EQ(serial.energy[i], parallel.energy[i]);
    }
    ASSERT_EQ(serial.neighbours.size(), parallel.neighbours.size());
    for (size_t k = 0; k < serial.neighbours.size(); ++k) EXPECT_EQ(serial.neighbours[k].hessian, parallel.neighbours[k].hessian);
}

}  // namespace
}  // namespace ccbn
