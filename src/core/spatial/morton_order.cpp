#include "spatial/morton_order.h"

#include <algorithm>
#include <cstdint>
#include <tbb/parallel_sort.h>
#include <utility>

namespace ccbn {
namespace {

/// The low 21 bits of v spread to every third bit.
uint64_t spread_bits(uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
}

}  // namespace

std::vector<int> morton_order(const std::vector<Vec3>& points) {
    const int n = static_cast<int>(points.size());
    std::vector<int> order(n);
    if (n == 0) return order;
    Vec3 lo = points[0], hi = points[0];
    for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
    const double cells = double((1 << 21) - 1);
    std::vector<std::pair<uint64_t, int>> keyed(n);
    for (int i = 0; i < n; ++i) {
        const Vec3 u = (points[i] - lo) / extent * cells;
        uint64_t code = 0;
        for (int d = 0; d < 3; ++d) code |= spread_bits(static_cast<uint64_t>(std::clamp(u[d], 0.0, cells))) << d;
        keyed[i] = {code, i};
    }
    tbb::parallel_sort(keyed.begin(), keyed.end());
    for (int k = 0; k < n; ++k) order[k] = keyed[k].second;
    return order;
}

}  // namespace ccbn
