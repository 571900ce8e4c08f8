#pragma once
// The pair correlation function (PCF) of points on a surface: how many
// neighbours a point has at distance r, against a uniform random set of the
// same density. Random points give g = 1; blue noise a hole below about
// one spacing and decaying ripples; a lattice sharp peaks at its distances.
//
// Distances are chord (3D) lengths in units of the local spacing s_i =
// d_hex sqrt(rho_mean / rho_i), d_hex = sqrt(2 A / (sqrt(3) n)); with a
// Gaussian kernel k of width sigma,
//   g(r) = n / (n - 1) (1/n) sum_i sum_{j != i} k(r - d_ij / s_i) / (rho_u 2 pi r),
// rho_u = 2 / sqrt(3) points per unit area in those units (the DDA
// spectrum's). On a sphere this is exact for random points at every r.
// Beyond 200,000 points the sum over i runs over every k-th point only
// (base_stride), normalized to match.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct PairCorrelation {
    std::vector<double> radius;  ///< in local spacings
    std::vector<double> value;
};

struct PairCorrelationParams {
    double max_radius = 3;   ///< in spacings
    int samples = 150;
    double sigma = 0.05;     ///< kernel width, in spacings
};

/// spacing: each point's local spacing s_i (length units).
PairCorrelation pair_correlation(const std::vector<Vec3>& points, const std::vector<double>& spacing,
                                 const PairCorrelationParams& params = {});

}  // namespace ccbn
