// The measures of `ccbn analyze` against configurations with known answers:
// a hexagonal lattice (valence 6, spacing 1, spectral peaks at the lattice
// frequencies) and uniform random points (a flat spectrum).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/dda_spectrum.h"
#include "analysis/pair_correlation.h"
#include "analysis/point_set_analysis.h"
#include "analysis/spacing_statistics.h"
#include "rpd/restricted_power_diagram.h"
#include "sampling/random_surface_points.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

/// A hexagonal lattice of spacing a that tiles [0, cols a] x [0, rows a sqrt(3)/2].
struct HexLattice {
    SurfaceMesh mesh;
    std::vector<Vec3> points;
    std::vector<bool> interior;  ///< far enough from the rectangle's sides for a full hexagon
};

HexLattice hex_lattice(int cols, int rows, double a) {
    HexLattice h;
    const double dy = a * std::sqrt(3.0) / 2;
    h.mesh = test::rectangle(cols * a, rows * dy);
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) {
            Vec3 p((i + 0.25 + 0.5 * (j % 2)) * a, (j + 0.5) * dy, 0);
            h.points.push_back(p);
            h.interior.push_back(p.x() > 1.5 * a && p.x() < cols * a - 1.5 * a && p.y() > 1.5 * a &&
                                 p.y() < rows * dy - 1.5 * a);
        }
    return h;
}

TEST(Analysis, HexagonalLatticeHasValenceSixAndUnitSpacing) {
    HexLattice h = hex_lattice(30, 30, 0.1);
    std::vector<double> zero(h.points.size(), 0.0);
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(h.mesh, h.points, zero);
    int interior = 0;
    const double hexagon_area = std::sqrt(3.0) / 2 * 0.1 * 0.1;
    for (size_t i = 0; i < h.points.size(); ++i) {
        if (!h.interior[i]) continue;
        EXPECT_EQ(rpd.valence[i], 6) << "point " << i;
        EXPECT_NEAR(rpd.capacity[i], hexagon_area, 1e-12 * hexagon_area) << "point " << i;
        ++interior;
    }
    EXPECT_GT(interior, 600);

    AnalysisOptions options;
    options.spectrum = false;
    PointSetAnalysis a = analyze_point_set(h.mesh, h.points, zero, {}, options);
    EXPECT_NEAR(a.spacing.hexagonal_spacing, 0.1, 1e-12);  // the lattice tiles the rectangle exactly
    EXPECT_NEAR(a.spacing.min_relative, 1.0, 1e-9);
    EXPECT_NEAR(a.spacing.mean_relative, 1.0, 1e-9);
    EXPECT_GT(a.valence.share(6), 0.85);
}

TEST(Analysis, HexagonalLatticeSpectrumPeaksAtTheLatticeFrequencies) {
    HexLattice h = hex_lattice(40, 46, 1.0);
    std::vector<Vec3> normals(h.points.size(), Vec3(0, 0, 1));
    std::vector<double> spacing(h.points.size(), 1.0);
    Spectrum s = dda_spectrum(h.points, normals, spacing);
    // The reciprocal lattice of spacing 1: six peaks at |f| = 2 / sqrt(3).
    const double peak = 2 / std::sqrt(3.0);
    size_t best = 0;
    for (size_t k = 1; k < s.radial_power.size(); ++k)
        if (s.radial_power[k] > s.radial_power[best]) best = k;
    EXPECT_NEAR(s.radial_frequency[best], peak, 0.04);
    // The image's brightest pixels sit on that circle, 60 degrees apart.
    const int size = s.params.image_size;
    double brightest = -1;
    int bx = 0, by = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            double f = std::hypot(s.image_frequency(x), s.image_frequency(y));
            if (f > 0.5 && f < 1.5 && s.image[y * size + x] > brightest) brightest = s.image[y * size + x], bx = x, by = y;
        }
    const double pitch = s.image_frequency(1) - s.image_frequency(0);
    EXPECT_NEAR(std::hypot(s.image_frequency(bx), s.image_frequency(by)), peak, 1.5 * pitch);
    const double angle = std::atan2(s.image_frequency(by), s.image_frequency(bx));
    const double step = 3.14159265358979 / 3;  // to the nearest multiple of 60 degrees from 90
    const double off = std::remainder(angle - step / 2, step);
    EXPECT_LT(std::abs(off), 0.1) << "peak at angle " << angle;
    EXPECT_GT(brightest, 10);
    // Between the peaks the lattice has nothing: low power near f = 0.5.
    EXPECT_LT(s.radial_power[s.radial_power.size() / 8], 0.2);
}

TEST(Analysis, RandomPointsHaveAFlatSpectrum) {
    SurfaceMesh sphere = test::icosphere(5);
    std::vector<Vec3> points = random_surface_points(sphere, 20000, 7);
    PointSetAnalysis a = analyze_point_set(sphere, points, std::vector<double>(points.size(), 0.0), {});
    double sum = 0;
    int count = 0;
    for (size_t k = 0; k < a.spectrum.radial_frequency.size(); ++k)
        if (a.spectrum.radial_frequency[k] > 0.5) {
            EXPECT_NEAR(a.spectrum.radial_power[k], 1.0, 0.15) << "f = " << a.spectrum.radial_frequency[k];
            sum += a.spectrum.radial_power[k], ++count;
        }
    EXPECT_NEAR(sum / count, 1.0, 0.03);
    EXPECT_LT(a.spacing.min_relative, 0.1);  // random points come close
}

}  // namespace
}  // namespace ccbn

namespace ccbn {
namespace {

double pcf_at(const PairCorrelation& g, double r) {
    size_t best = 0;
    for (size_t k = 0; k < g.radius.size(); ++k)
        if (std::abs(g.radius[k] - r) < std::abs(g.radius[best] - r)) best = k;
    return g.value[best];
}

TEST(PairCorrelation, RandomPointsOnASphereGiveOne) {
    const SurfaceMesh sphere = test::icosphere(4);
    const int n = 20000;
    const std::vector<Vec3> points = random_surface_points(sphere, n, 12);
    const std::vector<double> spacing(n, hexagonal_spacing(surface_area(sphere), n));
    const PairCorrelation g = pair_correlation(points, spacing);
    double sum = 0;
    int count = 0;
    for (size_t k = 0; k < g.radius.size(); ++k) {
        if (g.radius[k] < 0.5 || g.radius[k] > 2.9) continue;
        EXPECT_NEAR(g.value[k], 1.0, 0.06) << "r = " << g.radius[k];
        sum += g.value[k], ++count;
    }
    EXPECT_NEAR(sum / count, 1.0, 0.01);
}

TEST(PairCorrelation, AHexagonalLatticeHasPeaksAtItsDistances) {
    HexLattice h = hex_lattice(60, 60, 0.1);
    const std::vector<double> spacing(h.points.size(), 0.1);
    const PairCorrelation g = pair_correlation(h.points, spacing);
    // Lattice distances 1, sqrt(3), 2 (6 neighbours each): a shell of 6 at r
    // under a kernel of width 0.05 reads 6.6 / r (less at the sides, where
    // points miss neighbours); nothing in between or below.
    EXPECT_GT(pcf_at(g, 1.0), 5.0);
    for (double peak : {std::sqrt(3.0), 2.0}) EXPECT_GT(pcf_at(g, peak), 2.5) << "r = " << peak;
    for (double gap : {0.5, 0.8, 1.4, 2.3}) EXPECT_LT(pcf_at(g, gap), 0.05) << "r = " << gap;
}

TEST(RadialPowerMeasures, WhiteNoiseHasNoBandAndALatticeOscillatesStrongly) {
    const SurfaceMesh sphere = test::icosphere(4);
    AnalysisOptions options;
    const std::vector<Vec3> random = random_surface_points(sphere, 4000, 3);
    const PointSetAnalysis white = analyze_point_set(sphere, random, std::vector<double>(4000, 0.0), {}, options);
    // White noise has no band: nu_eff is where the estimator's resolution starts.
    EXPECT_NEAR(white.radial.effective_nyquist, resolved_frequency(options.spectrum_params), 0.04);
    EXPECT_LT(white.radial.oscillation, 0.6);
    HexLattice h = hex_lattice(60, 60, 0.1);
    const PointSetAnalysis lattice =
        analyze_point_set(h.mesh, h.points, std::vector<double>(h.points.size(), 0.0), {}, options);
    EXPECT_GT(lattice.radial.effective_nyquist, 0.8);  // nothing below the first lattice frequency, 2/sqrt(3)
    EXPECT_GT(lattice.radial.oscillation, 2);
    EXPECT_NEAR(lattice.radial.peak_frequency, 2 / std::sqrt(3.0), 0.05);
}

}  // namespace
}  // namespace ccbn
