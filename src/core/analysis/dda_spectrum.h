#pragma once
// Spectral analysis of points on a surface by Differential Domain Analysis
// (Wei and Wang 2011): the Fourier transform of the distribution of the
// differentials between nearby points, each expressed in its base point's
// tangent plane and in units of its local spacing, so curved surfaces and
// adaptive densities read like flat uniform ones. Frequencies are in units of
// 1 / spacing, where the spacing is d_hex = sqrt(2 A / (sqrt(3) n)) (scaled
// by (rho_mean / rho)^(1/2) with a density).
//
// Estimator, with a Gaussian window w of width sigma over the differentials:
//   P(f) = 1 + (1/N) sum_i sum_{j != i} w(d_ij) cos(2 pi f . d_ij) - rho_u W(f)
// where the last term (rho_u = 2/sqrt(3) points per unit area, W the window's
// transform) is what a uniform random set would contribute, so random points
// give P = 1 at every frequency, and the self terms give the 1.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct SpectrumParams {
    double max_frequency = 4;   ///< image and curves cover |f| <= this
    int image_size = 129;       ///< pixels per side (odd: f = 0 in the centre)
    int radial_samples = 128;
    double window_sigma = 1.5;  ///< in spacings
    double window_radius = 4.5; ///< pairs farther apart are left out
    double bin_size = 1.0 / 64; ///< of the differential histograms, in spacings
};

struct Spectrum {
    SpectrumParams params;
    std::vector<double> image;            ///< image_size^2, row-major, row = f_y from -max to +max
    std::vector<double> radial_frequency;
    std::vector<double> radial_power;
    std::vector<double> anisotropy_frequency;
    std::vector<double> anisotropy_db;    ///< 10 log10(variance / mean^2) over each annulus of the image
    double image_frequency(int k) const;  ///< frequency of pixel column (or row) k
};

/// Base points of the estimators over large sets: every point up to
/// 200,000, then every k-th one (the differentials of all points around
/// each), so a million points cost what 200,000 do; the estimate of an
/// average over bases changes by far less than its own noise.
int base_stride(int n);

/// points with their unit normals and local spacings (in length units).
Spectrum dda_spectrum(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                      const std::vector<double>& spacing, const SpectrumParams& params = {});

}  // namespace ccbn
