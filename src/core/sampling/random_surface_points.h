#pragma once
// Points drawn at random on the surface with probability proportional to
// density x area: exactly n points, reproducible from the seed.
#include <cstdint>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct SurfaceSample {
    Vec3 position;
    int triangle;
    double density;  ///< rho interpolated at the position
};

std::vector<SurfaceSample> random_surface_samples(const SurfaceMesh& mesh, int n, std::uint64_t seed);
/// The positions of random_surface_samples.
std::vector<Vec3> random_surface_points(const SurfaceMesh& mesh, int n, std::uint64_t seed);

}  // namespace ccbn
