#include "sampling/random_surface_points.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace ccbn {
namespace {

// Uniform in [0, 1) from the raw engine output, so the sequence does not
// depend on the standard library's distribution implementation.
double unit_random(std::mt19937_64& engine) { return (engine() >> 11) * 0x1.0p-53; }

std::vector<double> cumulative_triangle_mass(const SurfaceMesh& mesh) {
    std::vector<double> cumulative(mesh.triangle_count());
    double sum = 0;
    for (int t = 0; t < mesh.triangle_count(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        sum += triangle_area(mesh, t) * (mesh.density[tri[0]] + mesh.density[tri[1]] + mesh.density[tri[2]]);
        cumulative[t] = sum;
    }
    return cumulative;
}

}  // namespace

std::vector<SurfaceSample> random_surface_samples(const SurfaceMesh& mesh, int n, std::uint64_t seed) {
    std::mt19937_64 engine(seed);
    std::vector<double> cumulative = cumulative_triangle_mass(mesh);
    std::vector<SurfaceSample> points;
    points.reserve(n);
    while (static_cast<int>(points.size()) < n) {
        double pick = unit_random(engine) * cumulative.back();
        int t = static_cast<int>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
        t = std::min(t, mesh.triangle_count() - 1);
        // Uniform point in the triangle (square-root warp), then accept it in
        // proportion to the linear density there.
        double r1 = std::sqrt(unit_random(engine)), r2 = unit_random(engine);
        double b0 = 1 - r1, b1 = r1 * (1 - r2), b2 = r1 * r2;
        const Triangle& tri = mesh.triangles[t];
        double rho = b0 * mesh.density[tri[0]] + b1 * mesh.density[tri[1]] + b2 * mesh.density[tri[2]];
        double rho_max = std::max({mesh.density[tri[0]], mesh.density[tri[1]], mesh.density[tri[2]]});
        if (unit_random(engine) * rho_max > rho) continue;
        points.push_back({b0 * mesh.corner(t, 0) + b1 * mesh.corner(t, 1) + b2 * mesh.corner(t, 2), t, rho});
    }
    return points;
}

std::vector<Vec3> random_surface_points(const SurfaceMesh& mesh, int n, std::uint64_t seed) {
    std::vector<Vec3> points;
    points.reserve(n);
    for (const SurfaceSample& s : random_surface_samples(mesh, n, seed)) points.push_back(s.position);
    return points;
}

}  // namespace ccbn
