// The restricted power diagram against brute force, finite differences and
// symmetry.
#include <gtest/gtest.h>

#include <random>

#include "brute_force_rpd.h"
#include "mesh/surface_mesh.h"
#include "rpd/restricted_power_diagram.h"
#include "sampling/random_surface_points.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

struct Sites {
    std::vector<Vec3> x;
    std::vector<double> w;
};

/// Random sites on the surface with random weights of up to `weight_scale`
/// times the mean cell area, a few pushed off the surface.
Sites random_sites(const SurfaceMesh& mesh, int n, unsigned seed, double weight_scale, double off_surface = 0) {
    Sites s;
    s.x = random_surface_points(mesh, n, seed);
    std::mt19937 engine(seed + 7);
    std::uniform_real_distribution<double> u(-1, 1);
    double cell = surface_area(mesh) / n;
    for (int i = 0; i < n; ++i) s.w.push_back(weight_scale * cell * u(engine));
    for (int i = 0; i < n; i += 5) s.x[i] += off_surface * std::sqrt(cell) * Vec3(u(engine), u(engine), u(engine));
    return s;
}

void expect_matches_brute_force(const SurfaceMesh& mesh, const Sites& s) {
    test::ReferenceCells ref = test::brute_force_cells(mesh, s.x, s.w);
    // Both neighbour searches must give the same, exact diagram.
    for (NeighbourSearch search :
         {NeighbourSearch::LiftedKnn, NeighbourSearch::RegularTriangulation, NeighbourSearch::PowerTree}) {
        SCOPED_TRACE(search == NeighbourSearch::LiftedKnn             ? "lifted k-NN"
                     : search == NeighbourSearch::RegularTriangulation ? "regular triangulation"
                                                                       : "power tree");
        RpdOptions options;
        options.search = search;
        RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, s.x, s.w, options);
        const double total = density_integral(mesh);
        EXPECT_NEAR(rpd.total_capacity(), total, 1e-12 * total);
        for (size_t i = 0; i < s.x.size(); ++i) {
            EXPECT_NEAR(rpd.capacity[i], ref.capacity[i], 1e-12 * total) << "cell " << i;
            EXPECT_LE((rpd.first_moment[i] - ref.first_moment[i]).norm(), 1e-11 * total) << "cell " << i;
            EXPECT_NEAR(rpd.energy[i], ref.energy[i], 1e-11 * total) << "cell " << i;
        }
    }
}

TEST(RestrictedPowerDiagram, ClosedMeshMatchesBruteForce) {
    SurfaceMesh mesh = test::icosphere(2);
    test::randomize_density(mesh, 3);
    for (unsigned seed : {1u, 2u, 3u}) expect_matches_brute_force(mesh, random_sites(mesh, 40, seed, 0.5));
}

TEST(RestrictedPowerDiagram, OpenMeshMatchesBruteForce) {
    SurfaceMesh mesh = test::bumpy_grid(6);
    test::randomize_density(mesh, 4);
    for (unsigned seed : {4u, 5u}) expect_matches_brute_force(mesh, random_sites(mesh, 30, seed, 0.5));
}

TEST(RestrictedPowerDiagram, TwoComponentMeshMatchesBruteForce) {
    SurfaceMesh mesh = test::two_components();
    for (unsigned seed : {6u, 7u}) expect_matches_brute_force(mesh, random_sites(mesh, 30, seed, 0.5));
}

TEST(RestrictedPowerDiagram, HiddenAndOffSurfaceSitesMatchBruteForce) {
    // Large random weights hide some sites; sites off the surface own cells
    // that do not contain them; coarse triangles make multi-piece cells.
    SurfaceMesh mesh = test::icosphere(1);
    Sites s = random_sites(mesh, 50, 11, 3.0, 0.5);
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, s.x, s.w);
    EXPECT_GT(rpd.empty_cells(), 0) << "the case should contain hidden sites";
    expect_matches_brute_force(mesh, s);
}

TEST(RestrictedPowerDiagram, WeightsSpreadOverManyCellAreasMatchBruteForce) {
    // Newton steps from random points spread the weights over tens of cell
    // areas: the lifted neighbourhoods stop certifying, the tree must not care.
    SurfaceMesh mesh = test::icosphere(3);
    test::randomize_density(mesh, 13);
    for (unsigned seed : {21u, 22u}) expect_matches_brute_force(mesh, random_sites(mesh, 60, seed, 30.0));
}

TEST(RestrictedPowerDiagram, ManySitesPerTriangleMatchBruteForce) {
    SurfaceMesh mesh = test::icosahedron();
    expect_matches_brute_force(mesh, random_sites(mesh, 120, 12, 0.3));
}

TEST(RestrictedPowerDiagram, HundredsOfCandidatesPerTriangleMatchBruteForce) {
    // Enough sites a triangle that the power tree's candidates are bucketed
    // (TriangleClipper::kGridCandidates), with small and widely spread weights.
    SurfaceMesh mesh = test::icosahedron();
    test::randomize_density(mesh, 5);
    expect_matches_brute_force(mesh, random_sites(mesh, 700, 31, 0.3, 0.2));
    expect_matches_brute_force(mesh, random_sites(mesh, 400, 32, 10.0));
}

TEST(RestrictedPowerDiagram, TinyNeighbourhoodsStillGiveTheExactDiagram) {
    // With 2 neighbours per site the certificate fails almost everywhere and
    // the wider searches must still find every cell.
    SurfaceMesh mesh = test::icosphere(2);
    Sites s = random_sites(mesh, 60, 19, 1.0, 0.3);
    RpdOptions options;
    options.site_neighbours = 2;
    options.search = NeighbourSearch::LiftedKnn;
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, s.x, s.w, options);
    EXPECT_GT(rpd.certificate_fallbacks, 0);
    test::ReferenceCells ref = test::brute_force_cells(mesh, s.x, s.w);
    for (size_t i = 0; i < s.x.size(); ++i) EXPECT_NEAR(rpd.capacity[i], ref.capacity[i], 1e-12 * 4 * M_PI);
}

TEST(RestrictedPowerDiagram, EqualWeightsGiveTheVoronoiDiagram) {
    SurfaceMesh mesh = test::icosphere(2);
    Sites s = random_sites(mesh, 60, 13, 0.0);
    std::vector<double> shifted(s.x.size(), 0.37);
    RestrictedPowerDiagram voronoi = compute_restricted_power_diagram(mesh, s.x, s.w);
    RestrictedPowerDiagram power = compute_restricted_power_diagram(mesh, s.x, shifted);
    test::ReferenceCells ref = test::brute_force_cells(mesh, s.x, s.w);
    for (size_t i = 0; i < s.x.size(); ++i) {
        EXPECT_NEAR(power.capacity[i], voronoi.capacity[i], 1e-12);
        EXPECT_NEAR(voronoi.capacity[i], ref.capacity[i], 1e-12);
    }
}

TEST(RestrictedPowerDiagram, IcosahedronSitesOnFineSphereHaveEqualCells) {
    SurfaceMesh sphere = test::icosphere(5);
    std::vector<Vec3> sites = test::icosahedron().positions;
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(sphere, sites, std::vector<double>(12, 0.0));
    double mean = rpd.total_capacity() / 12;
    for (double m : rpd.capacity) EXPECT_NEAR(m, mean, 1e-12 * mean);
    for (int v : rpd.valence) EXPECT_EQ(v, 5);
}

TEST(RestrictedPowerDiagram, WeightHessianMatchesFiniteDifferences) {
    SurfaceMesh mesh = test::icosphere(3);
    test::randomize_density(mesh, 9);
    Sites s = random_sites(mesh, 30, 14, 0.2);
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, s.x, s.w);
    const double h = 1e-7 * surface_area(mesh) / 30;
    int checked = 0;
    for (int j = 0; j < 30; j += 3) {
        Sites plus = s, minus = s;
        plus.w[j] += h;
        minus.w[j] -= h;
        auto mp = compute_restricted_power_diagram(mesh, plus.x, plus.w).capacity;
        auto mm = compute_restricted_power_diagram(mesh, minus.x, minus.w).capacity;
        std::vector<double> expected(30, 0.0);  // dm_i/dw_j from the Hessian
        for (const NeighbourPair& p : rpd.neighbours) {
            if (p.i == j) expected[p.j] -= p.hessian, expected[j] += p.hessian;
            if (p.j == j) expected[p.i] -= p.hessian, expected[j] += p.hessian;
        }
        for (int i = 0; i < 30; ++i) {
            double fd = (mp[i] - mm[i]) / (2 * h);
            EXPECT_NEAR(fd, expected[i], 1e-5 * (std::abs(expected[i]) + 1)) << "dm_" << i << "/dw_" << j;
            checked += expected[i] != 0;
        }
    }
    EXPECT_GT(checked, 30);
}

double functional_F(const SurfaceMesh& mesh, const Sites& s) {
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, s.x, s.w);
    double target = density_integral(mesh) / s.x.size(), f = 0;
    for (size_t i = 0; i < s.x.size(); ++i) f += rpd.energy[i] - s.w[i] * (rpd.capacity[i] - target);
    return f;
}

TEST(RestrictedPowerDiagram, PositionGradientMatchesFiniteDifferences) {
    SurfaceMesh mesh = test::icosphere(3);
    test::randomize_density(mesh, 10);
    Sites s = random_sites(mesh, 25, 15, 0.2);
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, s.x, s.w);
    const double h = 1e-6;
    for (int i = 0; i < 25; i += 4) {
        Vec3 gradient = 2 * rpd.capacity[i] * (s.x[i] - rpd.barycenter(i, s.x[i]));
        // On the sphere the tangent part is what the optimizer uses: check
        // the full 3D gradient (which contains it) along each axis.
        for (int axis = 0; axis < 3; ++axis) {
            Sites plus = s, minus = s;
            plus.x[i][axis] += h;
            minus.x[i][axis] -= h;
            double fd = (functional_F(mesh, plus) - functional_F(mesh, minus)) / (2 * h);
            EXPECT_NEAR(fd, gradient[axis], 1e-6 + 1e-5 * gradient.norm()) << "site " << i << " axis " << axis;
        }
        Vec3 normal = s.x[i].normalized();
        Vec3 tangent = normal.cross(Vec3(0.3, -0.5, 0.8)).normalized();
        Sites plus = s, minus = s;
        plus.x[i] += h * tangent;
        minus.x[i] -= h * tangent;
        double fd = (functional_F(mesh, plus) - functional_F(mesh, minus)) / (2 * h);
        EXPECT_NEAR(fd, gradient.dot(tangent), 1e-6 + 1e-5 * gradient.norm());
    }
}

TEST(RestrictedPowerDiagram, BisectorMomentsGiveTheCapacityPositionDerivatives) {
    // dm_i/dx_j = 2 (H_ij x_j - M_ij) for neighbours, dm_i/dx_i = 2 sum_j (M_ij - H_ij x_i):
    // the derivatives CapCVT needs, against central differences in 3D.
    SurfaceMesh mesh = test::icosphere(3);
    test::randomize_density(mesh, 11);
    Sites s = random_sites(mesh, 25, 16, 0.2);
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, s.x, s.w);
    const double h = 1e-6;
    int checked = 0;
    for (int j = 0; j < 25; j += 4) {
        std::vector<Vec3> expected(25, Vec3::Zero());  // dm_i/dx_j
        for (const NeighbourPair& p : rpd.neighbours) {
            if (p.i != j && p.j != j) continue;
            int other = p.i == j ? p.j : p.i;
            expected[other] += 2 * (p.hessian * s.x[j] - p.bisector_moment);
            expected[j] += 2 * (p.bisector_moment - p.hessian * s.x[j]);
        }
        for (int axis = 0; axis < 3; ++axis) {
            Sites plus = s, minus = s;
            plus.x[j][axis] += h;
            minus.x[j][axis] -= h;
            auto mp = compute_restricted_power_diagram(mesh, plus.x, plus.w).capacity;
            auto mm = compute_restricted_power_diagram(mesh, minus.x, minus.w).capacity;
            for (int i = 0; i < 25; ++i) {
                double fd = (mp[i] - mm[i]) / (2 * h);
                EXPECT_NEAR(fd, expected[i][axis], 1e-6 + 1e-5 * expected[i].norm()) << "dm_" << i << "/dx_" << j;
                checked += expected[i][axis] != 0;
            }
        }
    }
    EXPECT_GT(checked, 60);
}

TEST(RestrictedPowerDiagram, GeometryPiecesCoverTheSurface) {
    SurfaceMesh mesh = test::icosphere(2);
    Sites s = random_sites(mesh, 50, 18, 0.3);
    RpdOptions options;
    options.keep_geometry = true;
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, s.x, s.w, options);
    std::vector<double> area(50, 0.0);
    for (const CellPiece& piece : rpd.pieces) {
        for (int k = 1; k + 1 < piece.vertex_count; ++k) {
            const Vec3& a = rpd.piece_points[piece.first_vertex];
            area[piece.site] += 0.5 * (rpd.piece_points[piece.first_vertex + k] - a)
                                          .cross(rpd.piece_points[piece.first_vertex + k + 1] - a)
                                          .norm();
        }
    }
    for (int i = 0; i < 50; ++i) EXPECT_NEAR(area[i], rpd.capacity[i], 1e-12);  // density 1
}

}  // namespace
}  // namespace ccbn
