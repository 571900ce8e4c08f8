#pragma once
// Poisson-disk points with exactly n points: weighted sample elimination
// (Yuksel 2015, "Sample Elimination for Generating Poisson Disk Sample Sets").
// 5n random candidates (density x area); each carries the weight of its close
// neighbours, and the most crowded candidate is removed until n remain.
// Distances are 3D; with a varying density the radius scales as rho^(-1/2).
#include <cstdint>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct SampleEliminationParams {
    double candidate_factor = 5;  ///< candidates per output point
    double alpha = 8;             ///< weight falloff exponent
    double beta = 0.65, gamma = 1.5;  ///< the lower radius bound r_min = r_max (1 - (n/M)^gamma) beta
};

std::vector<Vec3> poisson_disk_points(const SurfaceMesh& mesh, int n, std::uint64_t seed,
                                      const SampleEliminationParams& params = {});

}  // namespace ccbn
