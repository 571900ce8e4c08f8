// The corner owners' envelope maximum against dense sampling of the triangle.
#include <gtest/gtest.h>

#include <random>

#include "rpd/owner_envelope.h"

namespace ccbn {
namespace {

struct Case {
    Vec3 corners[3], x[3];
    double w[3];
    double least_power(const Vec3& p) const {
        double least = INFINITY;
        for (int o = 0; o < 3; ++o) least = std::min(least, (p - x[o]).squaredNorm() - w[o]);
        return least;
    }
    /// max over a fine barycentric grid, and the old bound min_o max_corner pow_o.
    double sampled_maximum(int steps) const {
        double top = -INFINITY;
        for (int i = 0; i <= steps; ++i)
            for (int j = 0; i + j <= steps; ++j) {
                const double s = double(i) / steps, t = double(j) / steps;
                top = std::max(top, least_power(corners[0] + s * (corners[1] - corners[0]) + t * (corners[2] - corners[0])));
            }
        return top;
    }
    double corner_bound() const {
        double bound = INFINITY;
        for (int o = 0; o < 3; ++o) {
            double top = -INFINITY;
            for (const Vec3& c : corners) top = std::max(top, (c - x[o]).squaredNorm() - w[o]);
            bound = std::min(bound, top);
        }
        return bound;
    }
};

Case random_case(std::mt19937& engine, int distinct_owners) {
    std::uniform_real_distribution<double> unit(-1, 1), weight(-0.3, 0.3);
    Case c;
    for (Vec3& p : c.corners) p = Vec3(unit(engine), unit(engine), 0.2 * unit(engine));
    for (int o = 0; o < 3; ++o) {
        // Each owner near its corner, as the power-nearest site would be.
        c.x[o] = c.corners[o] + 0.4 * Vec3(unit(engine), unit(engine), unit(engine));
        c.w[o] = weight(engine);
    }
    for (int o = distinct_owners; o < 3; ++o) c.x[o] = c.x[0], c.w[o] = c.w[0];
    return c;
}

TEST(OwnerEnvelope, BoundsTheEnvelopeTightlyAndNeverAboveTheCornerBound) {
    std::mt19937 engine(3);
    int tighter = 0;
    for (int distinct : {1, 2, 3})
        for (int trial = 0; trial < 200; ++trial) {
            const Case c = random_case(engine, distinct);
            const double bound = owner_envelope_maximum(c.corners, c.x, c.w);
            const double sampled = c.sampled_maximum(120);
            double size = 0;
            for (int k = 0; k < 3; ++k) size = std::max(size, (c.corners[(k + 1) % 3] - c.corners[k]).squaredNorm());
            ASSERT_GE(bound, sampled) << "distinct owners " << distinct << ", trial " << trial;
            EXPECT_LE(bound, sampled + 0.02 * size) << "distinct owners " << distinct << ", trial " << trial;
            EXPECT_LE(bound, c.corner_bound() + 1e-8 * (size + std::abs(bound)));
            tighter += bound < c.corner_bound() - 0.05 * size;
        }
    EXPECT_GT(tighter, 100);  // with two or three owners it is usually much tighter
}

TEST(OwnerEnvelope, TheThreeOwnersTiePointInsideIsTheMaximum) {
    // Three equal sites above an equilateral triangle's corners, pushed out:
    // the envelope peaks at the centre, which no corner or edge point shows.
    Case c;
    for (int k = 0; k < 3; ++k) {
        const double angle = 2 * M_PI * k / 3;
        c.corners[k] = Vec3(std::cos(angle), std::sin(angle), 0);
        c.x[k] = 1.2 * c.corners[k];
        c.w[k] = 0;
    }
    const double at_centre = c.least_power(Vec3::Zero());
    const double bound = owner_envelope_maximum(c.corners, c.x, c.w);
    EXPECT_GE(bound, at_centre);
    EXPECT_NEAR(bound, at_centre, 1e-8);
    EXPECT_GT(at_centre, c.least_power(0.5 * (c.corners[0] + c.corners[1])));
}

}  // namespace
}  // namespace ccbn
