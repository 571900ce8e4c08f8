#include "rpd/owner_envelope.h"

#include <algorithm>
#include <cmath>

namespace ccbn {
namespace {

struct Owners {
    Vec3 x[3];
    double w[3];
    int count = 0;

    double power(int o, const Vec3& p) const { return (p - x[o]).squaredNorm() - w[o]; }
    double least_power(const Vec3& p) const {
        double least = power(0, p);
        for (int o = 1; o < count; ++o) least = std::min(least, power(o, p));
        return least;
    }
    /// pow_a - pow_b, affine in p.
    double difference(int a, int b, const Vec3& p) const { return power(a, p) - power(b, p); }
};

}  // namespace

double owner_envelope_maximum(const Vec3 corners[3], const Vec3 owner_x[3], const double owner_w[3]) {
    Owners owners;
    for (int k = 0; k < 3; ++k) {
        bool seen = false;
        for (int o = 0; o < owners.count; ++o) seen |= owners.x[o] == owner_x[k] && owners.w[o] == owner_w[k];
        if (!seen) owners.x[owners.count] = owner_x[k], owners.w[owners.count++] = owner_w[k];
    }
    double top = -INFINITY;
    for (int k = 0; k < 3; ++k) top = std::max(top, owners.least_power(corners[k]));
    // Where an edge crosses the bisector of two owners.
    for (int a = 0; a < owners.count; ++a)
        for (int b = a + 1; b < owners.count; ++b)
            for (int k = 0; k < 3; ++k) {
                const Vec3 &p = corners[k], &q = corners[(k + 1) % 3];
                const double gp = owners.difference(a, b, p), gq = owners.difference(a, b, q);
                if ((gp < 0) == (gq < 0) || gp == gq) continue;
                top = std::max(top, owners.least_power(p + gp / (gp - gq) * (q - p)));
            }
    // Where the three tie: x = c0 + s e1 + t e2 with both differences zero
    // (they are affine, so the 2x2 system comes from their values at the corners).
    if (owners.count == 3) {
        double g[2][3];
        for (int r = 0; r < 2; ++r)
            for (int k = 0; k < 3; ++k) g[r][k] = owners.difference(0, r + 1, corners[k]);
        const double a11 = g[0][1] - g[0][0], a12 = g[0][2] - g[0][0];
        const double a21 = g[1][1] - g[1][0], a22 = g[1][2] - g[1][0];
        const double det = a11 * a22 - a12 * a21;
        if (det != 0) {
            const double s = (-g[0][0] * a22 + a12 * g[1][0]) / det;
            const double t = (-a11 * g[1][0] + a21 * g[0][0]) / det;
            if (s >= 0 && t >= 0 && s + t <= 1)
                top = std::max(top, owners.least_power(corners[0] + s * (corners[1] - corners[0]) +
                                                       t * (corners[2] - corners[0])));
        }
    }
    double size = 0;
    for (int k = 0; k < 3; ++k) size = std::max(size, (corners[(k + 1) % 3] - corners[k]).squaredNorm());
    for (int o = 0; o < owners.count; ++o) size = std::max(size, (corners[0] - owners.x[o]).squaredNorm());
    return top + 1e-9 * (size + std::abs(top));
}

}  // namespace ccbn
