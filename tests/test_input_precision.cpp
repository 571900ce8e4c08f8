// The numbers in the user's file are the numbers the diagram sees: capacities
// against an exact reference computed on the file's own decimals, and
// relative capacities that do not move when the mesh is far from the origin
// or in other units.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "brute_force_rpd.h"
#include "mesh/mesh_loader.h"
#include "rpd/restricted_power_diagram.h"
#include "sampling/random_surface_points.h"
#include "temp_dir.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

std::string off_text(const std::vector<std::string>& coordinates, const std::vector<Triangle>& triangles) {
    std::string text = "OFF\n" + std::to_string(coordinates.size() / 3) + " " + std::to_string(triangles.size()) + " 0\n";
    for (size_t v = 0; v < coordinates.size(); v += 3)
        text += coordinates[v] + " " + coordinates[v + 1] + " " + coordinates[v + 2] + "\n";
    for (const Triangle& t : triangles)
        text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
    return text;
}

std::string decimal(double value, const char* format) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, value);
    return buffer;
}

double max_difference_in_mean_cells(const std::vector<double>& a, const std::vector<double>& b, double mean_cell) {
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / mean_cell);
    return worst;
}

TEST(InputPrecision, CapacitiesMatchAnExactReferenceOnTheFilesNumbers) {
    // A bumpy sphere of radius ~123 written with six decimals: nine
    // significant digits, which no float holds.
    SurfaceMesh shape = test::icosphere(2);
    std::mt19937 engine(5);
    std::uniform_real_distribution<double> bump(0.97, 1.03);
    std::vector<std::string> written;
    for (const Vec3& p : shape.positions) {
        const double r = 123.456789 * bump(engine);
        for (int axis = 0; axis < 3; ++axis) written.push_back(decimal(r * p[axis] + 0.5, "%.6f"));
    }
    test::TempDir dir;
    const LoadedMesh loaded = load_mesh(dir.file("bumpy.off", off_text(written, shape.triangles)));

    // The reference reads the same decimals with strtod, on its own.
    SurfaceMesh reference = shape, rounded = shape;
    for (size_t v = 0; v < shape.positions.size(); ++v)
        for (int axis = 0; axis < 3; ++axis) {
            reference.positions[v][axis] = std::strtod(written[3 * v + axis].c_str(), nullptr);
            rounded.positions[v][axis] = static_cast<float>(reference.positions[v][axis]);
        }

    const int n = 40;
    std::vector<Vec3> sites = random_surface_points(reference, n, 9);
    std::vector<double> weights(n);
    const double mean_cell = surface_area(reference) / n;
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for (double& w : weights) w = u(engine) * mean_cell;

    const RestrictedPowerDiagram rpd = compute_restricted_power_diagram(loaded.mesh, sites, weights);
    const test::ReferenceCells exact = test::brute_force_cells(reference, sites, weights);
    EXPECT_LT(max_difference_in_mean_cells(rpd.capacity, exact.capacity, mean_cell), 1e-9);

    // The check has teeth: the same mesh through float32 misses by far more.
    const test::ReferenceCells through_float = test::brute_force_cells(rounded, sites, weights);
    EXPECT_GT(max_difference_in_mean_cells(through_float.capacity, exact.capacity, mean_cell), 1e-8);
}

/// `value` rounded to a multiple of 2^-bits: such numbers stay exact under
/// the translation and scaling below, so any change is the engine's.
double dyadic(double value, int bits) { return std::ldexp(std::round(std::ldexp(value, bits)), -bits); }

struct Frame {
    const char* name;
    Vec3 offset;
    double scale;
};

TEST(InputPrecision, RelativeCapacitiesDoNotDependOnTranslationOrScale) {
    SurfaceMesh shape = test::icosphere(3);
    for (Vec3& p : shape.positions)
        for (int axis = 0; axis < 3; ++axis) p[axis] = dyadic(p[axis], 20);
    const int n = 300;
    std::vector<Vec3> sites = random_surface_points(shape, n, 4);
    for (Vec3& x : sites)
        for (int axis = 0; axis < 3; ++axis) x[axis] = dyadic(x[axis], 20);
    std::vector<double> weights(n);
    std::mt19937 engine(8);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    const double mean_cell = surface_area(shape) / n;
    for (double& w : weights) w = dyadic(u(engine) * mean_cell, 30);

    test::TempDir dir;
    std::vector<double> baseline;
    for (const Frame& frame : {Frame{"as is", Vec3::Zero(), 1.0}, Frame{"translated by 1e7", Vec3(1e7, -1e7, 1e7), 1.0},
                               Frame{"scaled by 1e6", Vec3::Zero(), 1e6}}) {
        SCOPED_TRACE(frame.name);
        std::vector<std::string> written;
        for (const Vec3& p : shape.positions)
            for (int axis = 0; axis < 3; ++axis) written.push_back(decimal(p[axis] * frame.scale + frame.offset[axis], "%.17g"));
        const LoadedMesh loaded = load_mesh(dir.file(std::string(frame.name) + ".off", off_text(written, shape.triangles)));
        std::vector<Vec3> x;
        std::vector<double> w;
        for (int i = 0; i < n; ++i) {
            x.push_back(sites[i] * frame.scale + frame.offset);
            w.push_back(weights[i] * frame.scale * frame.scale);
        }
        const RestrictedPowerDiagram rpd = compute_restricted_power_diagram(loaded.mesh, x, w);
        const double mean = rpd.total_capacity() / n;
        std::vector<double> relative;
        for (double m : rpd.capacity) relative.push_back(m / mean);
        EXPECT_NEAR(surface_area(loaded.mesh) / (frame.scale * frame.scale), surface_area(shape), 1e-12 * surface_area(shape));
        if (baseline.empty()) {
            baseline = relative;
            continue;
        }
        EXPECT_LT(max_difference_in_mean_cells(relative, baseline, 1.0), 1e-9);
    }
}

}  // namespace
}  // namespace ccbn
