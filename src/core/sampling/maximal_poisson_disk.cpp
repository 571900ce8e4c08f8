#include "sampling/maximal_poisson_disk.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "spatial/hash_grid.h"

namespace ccbn {
namespace {

double unit_random(std::mt19937_64& engine) { return (engine() >> 11) * 0x1.0p-53; }

/// The samples in a hash grid of cells as wide as the largest disk: a disk
/// that holds p has its centre in p's 27 cells.
class DiskGrid {
public:
    explicit DiskGrid(double cell) : grid_(cell) {}

    void add(const DiskSample& s) {
        grid_.add(s.position, static_cast<int>(samples_.size()));
        samples_.push_back(s);
    }
    /// Some sample's disk holds every one of the points.
    template <int K>
    bool covered(const Vec3 (&points)[K]) const {
        return grid_.any_near(points[0], [&](const Vec3& centre, int i) {
            const double r2 = samples_[i].radius * samples_[i].radius;
            for (const Vec3& p : points)
                if ((p - centre).squaredNorm() >= r2) return false;
            return true;
        });
    }
    std::vector<DiskSample> release() { return std::move(samples_); }

private:
    HashGrid<int> grid_;
    std::vector<DiskSample> samples_;
};

struct Fragment {
    Vec3 corner[3];
    double density[3];
    int triangle;
    double area;
};

double fragment_area(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * (b - a).cross(c - a).norm(); }

double longest_edge(const Fragment& f) {
    return std::max({(f.corner[1] - f.corner[0]).norm(), (f.corner[2] - f.corner[1]).norm(),
                     (f.corner[0] - f.corner[2]).norm()});
}

/// The four halves-of-edges children.
void split(const Fragment& f, std::vector<Fragment>& out) {
    const Vec3 m[3] = {0.5 * (f.corner[0] + f.corner[1]), 0.5 * (f.corner[1] + f.corner[2]),
                       0.5 * (f.corner[2] + f.corner[0])};
    const double d[3] = {0.5 * (f.density[0] + f.density[1]), 0.5 * (f.density[1] + f.density[2]),
                         0.5 * (f.density[2] + f.density[0])};
    const Fragment children[4] = {{{f.corner[0], m[0], m[2]}, {f.density[0], d[0], d[2]}, f.triangle, f.area / 4},
                                  {{m[0], f.corner[1], m[1]}, {d[0], f.density[1], d[1]}, f.triangle, f.area / 4},
                                  {{m[2], m[1], f.corner[2]}, {d[2], d[1], f.density[2]}, f.triangle, f.area / 4},
                                  {{m[0], m[1], m[2]}, {d[0], d[1], d[2]}, f.triangle, f.area / 4}};
    out.insert(out.end(), std::begin(children), std::end(children));
}

}  // namespace

std::vector<DiskSample> maximal_poisson_disk(const SurfaceMesh& mesh, double r0, std::uint64_t seed) {
    const double rho_mean = density_integral(mesh) / surface_area(mesh);
    const double rho_min = *std::min_element(mesh.density.begin(), mesh.density.end());
    const double r_max = r0 * std::sqrt(rho_mean / rho_min);
    auto radius_at = [&](double rho) { return r0 * std::sqrt(rho_mean / rho); };

    // The mesh's triangles, cut until no piece is wider than a disk.
    std::vector<Fragment> fragments, pending;
    for (int t = 0; t < mesh.triangle_count(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        Fragment f{{mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)},
                   {mesh.density[tri[0]], mesh.density[tri[1]], mesh.density[tri[2]]}, t, triangle_area(mesh, t)};
        if (f.area > 0) pending.push_back(f);
    }
    while (!pending.empty()) {
        std::vector<Fragment> next;
        for (const Fragment& f : pending)
            if (longest_edge(f) > r_max) split(f, next);
            else fragments.push_back(f);
        pending.swap(next);
    }

    DiskGrid grid(r_max);
    std::mt19937_64 engine(seed);
    std::vector<double> cumulative;
    const double smallest = 1e-6 * r0;
    while (!fragments.empty()) {
        // As many darts as fragments, each in a fragment chosen by area.
        cumulative.resize(fragments.size());
        double sum = 0;
        for (size_t k = 0; k < fragments.size(); ++k) cumulative[k] = sum += fragments[k].area;
        for (size_t dart = 0; dart < fragments.size(); ++dart) {
            const double pick = unit_random(engine) * sum;
            const size_t k = std::min(fragments.size() - 1, size_t(std::upper_bound(cumulative.begin(), cumulative.end(), pick) -
                                                                   cumulative.begin()));
            const Fragment& f = fragments[k];
            const double s = std::sqrt(unit_random(engine)), t = unit_random(engine);
            const double b[3] = {1 - s, s * (1 - t), s * t};
            const Vec3 p = b[0] * f.corner[0] + b[1] * f.corner[1] + b[2] * f.corner[2];
            const Vec3 probe[1] = {p};
            if (grid.covered(probe)) continue;
            const double rho = b[0] * f.density[0] + b[1] * f.density[1] + b[2] * f.density[2];
            grid.add({p, f.triangle, radius_at(rho)});
        }
        // What no disk covers, in smaller pieces; pieces below `smallest` are dropped.
        std::vector<Fragment> next;
        std::vector<Fragment> children;
        for (const Fragment& f : fragments) {
            if (grid.covered(f.corner)) continue;
            if (longest_edge(f) < smallest) continue;
            children.clear();
            split(f, children);
            for (const Fragment& c : children)
                if (!grid.covered(c.corner)) next.push_back(c);
        }
        fragments.swap(next);
    }
    return grid.release();
}

MpsCount maximal_poisson_disk_count(const SurfaceMesh& mesh, int n, std::uint64_t seed, int max_runs) {
    // A first guess from the packing density of random maximal disks (about
    // 0.55 of the plane covered by disks of radius r0 / 2).
    const double area = surface_area(mesh);
    double r0 = std::sqrt(area / (n * 0.55 * 3.14159265358979 / 4)) ;
    double below = 0, above = INFINITY;  // radii known to give more than n, fewer than n
    MpsCount best;
    size_t best_gap = SIZE_MAX;
    for (int run = 1; run <= max_runs; ++run) {
        std::vector<DiskSample> samples = maximal_poisson_disk(mesh, r0, seed);
        const size_t count = samples.size();
        const size_t gap = count > size_t(n) ? count - n : n - count;
        if (gap < best_gap) {
            best_gap = gap;
            best.samples = std::move(samples);
            best.r0 = r0;
        }
        best.runs = run;
        if (gap == 0) break;
        if (count > size_t(n)) below = std::max(below, r0);
        else above = std::min(above, r0);
        // The count goes as 1 / r0^2; stay inside the bracket, else bisect.
        double next = r0 * std::sqrt(double(count) / n);
        if (!(next > below && next < above)) next = std::isfinite(above) ? 0.5 * (below + above) : 2 * r0;
        if (std::isfinite(above) && above - below < 1e-12 * above) break;
        r0 = next;
    }
    best.exact = best_gap == 0;
    return best;
}

}  // namespace ccbn
