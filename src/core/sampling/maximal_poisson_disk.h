#pragma once
// Maximal Poisson-disk sampling (MPS) on a triangle mesh, the first baseline
// of the paper's Section 5: disks placed at random, none holding another
// sample, until no disk fits anywhere. Darts are thrown into the mesh's
// triangles, then into ever smaller uncovered pieces of them (the
// fragment scheme of Ebeida et al. 2011/2012 on the surface), so the result
// is maximal: every point of the surface lies within a disk.
//
// With a density, a sample s holds the disk of radius r(s) = r0 sqrt(rho_mean
// / rho(s)) (Euclidean, on the surface): dense regions get small disks.
#include <cstdint>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct DiskSample {
    Vec3 position;
    int triangle;
    double radius;  ///< of its disk
};

/// Every sample's disk holds no other sample (|x_j - x_i| >= r(x_i) for i
/// placed before j), and every point of the surface lies within some
/// sample's disk, up to pieces below `1e-6 r0`.
std::vector<DiskSample> maximal_poisson_disk(const SurfaceMesh& mesh, double r0, std::uint64_t seed);

struct MpsCount {
    std::vector<DiskSample> samples;
    double r0 = 0;
    int runs = 0;     ///< MPS runs the search for r0 took
    bool exact = false;  ///< samples.size() == n; otherwise the closest count found
};

/// A maximal sampling with n points: r0 is searched (the count goes as
/// 1/r0^2) until a run gives exactly n, or else the closest of `max_runs`.
MpsCount maximal_poisson_disk_count(const SurfaceMesh& mesh, int n, std::uint64_t seed, int max_runs = 24);

}  // namespace ccbn
