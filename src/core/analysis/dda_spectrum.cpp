#include "analysis/dda_spectrum.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "spatial/point_tree.h"

namespace ccbn {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// An orthonormal tangent frame from a unit normal (Duff et al. 2017):
/// continuous and the same for equal normals, so a plane has one frame.
void tangent_frame(const Vec3& n, Vec3& t1, Vec3& t2) {
    const double sign = std::copysign(1.0, n.z());
    const double a = -1.0 / (sign + n.z()), b = n.x() * n.y() * a;
    t1 = Vec3(1 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
    t2 = Vec3(b, sign + n.y() * n.y() * a, -n.y());
}

/// Window-weighted differentials binned on a square grid and by length.
struct DifferentialHistograms {
    int bins = 0;  ///< per side of the square grid
    std::vector<double> grid;
    std::vector<double> radial;
    int bases = 0;  ///< points whose differentials were binned
};

DifferentialHistograms bin_differentials(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                         const std::vector<double>& spacing, const SpectrumParams& p) {
    const double radius = p.window_radius, h = p.bin_size;
    DifferentialHistograms hist;
    hist.bins = static_cast<int>(std::ceil(2 * radius / h));
    hist.grid.assign(static_cast<size_t>(hist.bins) * hist.bins, 0.0);
    hist.radial.assign(static_cast<int>(std::ceil(radius / (h / 4))), 0.0);
    const double max_spacing = *std::max_element(spacing.begin(), spacing.end());
    const PointTree tree(points);
    // A fixed number of blocks of points, each with its own histograms, summed
    // in block order: the same bits for any thread count.
    constexpr int kBlocks = 16;
    const int n = static_cast<int>(points.size());
    const int stride = base_stride(n);
    hist.bases = (n + stride - 1) / stride;
    std::vector<DifferentialHistograms> partial(kBlocks, hist);
    tbb::parallel_for(0, kBlocks, [&](int b) {
        DifferentialHistograms& mine = partial[b];
        std::vector<std::pair<int, double>> near;
        for (int k = int(std::int64_t(hist.bases) * b / kBlocks); k < int(std::int64_t(hist.bases) * (b + 1) / kBlocks); ++k) {
            const int i = k * stride;
            Vec3 t1, t2;
            tangent_frame(normals[i], t1, t2);
            tree.within_unsorted(points[i], radius * max_spacing, near);
            for (const auto& [j, squared] : near) {
                if (j == i) continue;
                const Vec3 d = points[j] - points[i];
                double u = d.dot(t1), v = d.dot(t2);
                // Keep the 3D length (a first-order log map), in local spacings.
                const double planar = std::hypot(u, v), length = std::sqrt(squared) / spacing[i];
                if (planar <= 0 || length >= radius) continue;
                u *= length / planar;
                v *= length / planar;
                const double w = std::exp(-length * length / (2 * p.window_sigma * p.window_sigma));
                const int bx = std::clamp(static_cast<int>((u + radius) / h), 0, mine.bins - 1);
                const int by = std::clamp(static_cast<int>((v + radius) / h), 0, mine.bins - 1);
                mine.grid[static_cast<size_t>(by) * mine.bins + bx] += w;
                mine.radial[std::min(static_cast<int>(length / (h / 4)), static_cast<int>(mine.radial.size()) - 1)] += w;
            }
        }
    });
    for (const DifferentialHistograms& mine : partial) {
        for (size_t k = 0; k < hist.grid.size(); ++k) hist.grid[k] += mine.grid[k];
        for (size_t k = 0; k < hist.radial.size(); ++k) hist.radial[k] += mine.radial[k];
    }
    return hist;
}

/// What uniform random points contribute through the window: rho_u W(f).
double window_term(double f, double sigma) {
    const double rho_u = 2 / std::sqrt(3.0);
    return rho_u * 2 * kPi * sigma * sigma * std::exp(-2 * kPi * kPi * sigma * sigma * f * f);
}

/// P on the image grid by a separable cosine transform of the grid histogram:
/// cos(a + b) = cos a cos b - sin a sin b.
std::vector<double> spectrum_image(const DifferentialHistograms& hist, int n, const Spectrum& s) {
    const SpectrumParams& p = s.params;
    const int k = p.image_size, b = hist.bins;
    std::vector<double> cos_table(static_cast<size_t>(k) * b), sin_table(cos_table.size());
    for (int f = 0; f < k; ++f)
        for (int c = 0; c < b; ++c) {
            double phase = 2 * kPi * s.image_frequency(f) * (-p.window_radius + (c + 0.5) * p.bin_size);
            cos_table[static_cast<size_t>(f) * b + c] = std::cos(phase);
            sin_table[static_cast<size_t>(f) * b + c] = std::sin(phase);
        }
    // a[fx][row] = sum over columns of grid[row][col] cos(2 pi fx u_col), b likewise with sin.
    std::vector<double> a(static_cast<size_t>(k) * b, 0.0), bs(a.size(), 0.0);
    for (int fx = 0; fx < k; ++fx)
        for (int row = 0; row < b; ++row) {
            const double* g = &hist.grid[static_cast<size_t>(row) * b];
            const double* ct = &cos_table[static_cast<size_t>(fx) * b];
            const double* st = &sin_table[static_cast<size_t>(fx) * b];
            double sc = 0, ss = 0;
            for (int col = 0; col < b; ++col) sc += g[col] * ct[col], ss += g[col] * st[col];
            a[static_cast<size_t>(fx) * b + row] = sc;
            bs[static_cast<size_t>(fx) * b + row] = ss;
        }
    std::vector<double> image(static_cast<size_t>(k) * k);
    for (int fy = 0; fy < k; ++fy)
        for (int fx = 0; fx < k; ++fx) {
            const double* ct = &cos_table[static_cast<size_t>(fy) * b];
            const double* st = &sin_table[static_cast<size_t>(fy) * b];
            const double* ar = &a[static_cast<size_t>(fx) * b];
            const double* br = &bs[static_cast<size_t>(fx) * b];
            double sum = 0;
            for (int row = 0; row < b; ++row) sum += ar[row] * ct[row] - br[row] * st[row];
            const double f = std::hypot(s.image_frequency(fx), s.image_frequency(fy));
            image[static_cast<size_t>(fy) * k + fx] = 1 + sum / n - window_term(f, p.window_sigma);
        }
    return image;
}

/// The radial average of cos(2 pi f . d) over directions is J0(2 pi f |d|).
void radial_power(const DifferentialHistograms& hist, int n, Spectrum& s) {
    const SpectrumParams& p = s.params;
    const double h = p.bin_size / 4;
    for (int k = 0; k < p.radial_samples; ++k) {
        const double f = (k + 0.5) * p.max_frequency / p.radial_samples;
        double sum = 0;
        for (size_t r = 0; r < hist.radial.size(); ++r)
            if (hist.radial[r] != 0) sum += hist.radial[r] * std::cyl_bessel_j(0.0, 2 * kPi * f * (r + 0.5) * h);
        s.radial_frequency.push_back(f);
        s.radial_power.push_back(1 + sum / n - window_term(f, p.window_sigma));
    }
}

void anisotropy(Spectrum& s) {
    const int k = s.params.image_size, centre = k / 2;
    const double pitch = s.image_frequency(1) - s.image_frequency(0);
    for (int ring = 1; ring < centre; ++ring) {
        double sum = 0, squares = 0;
        int count = 0;
        for (int y = 0; y < k; ++y)
            for (int x = 0; x < k; ++x) {
                if (std::abs(std::hypot(x - centre, y - centre) - ring) >= 0.5) continue;
                const double v = s.image[static_cast<size_t>(y) * k + x];
                sum += v, squares += v * v, ++count;
            }
        const double mean = sum / count, variance = std::max(squares / count - mean * mean, 1e-300);
        s.anisotropy_frequency.push_back(ring * pitch);
        s.anisotropy_db.push_back(10 * std::log10(variance / (mean * mean)));
    }
}

}  // namespace

int base_stride(int n) { return std::max(1, (n + 199999) / 200000); }

double Spectrum::image_frequency(int k) const {
    return -params.max_frequency + 2 * params.max_frequency * k / (params.image_size - 1);
}

Spectrum dda_spectrum(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                      const std::vector<double>& spacing, const SpectrumParams& params) {
    Spectrum s;
    s.params = params;
    if (points.size() < 2) return s;
    DifferentialHistograms hist = bin_differentials(points, normals, spacing, params);
    s.image = spectrum_image(hist, hist.bases, s);
    radial_power(hist, hist.bases, s);
    anisotropy(s);
    return s;
}

}  // namespace ccbn
