#pragma once
// Small generated meshes for the tests: an icosphere, a bumpy open grid and
// a two-component mesh. Built here so that tests do not depend on files.
#include <cmath>
#include <map>
#include <random>

#include "mesh/surface_mesh.h"

namespace ccbn::test {

inline SurfaceMesh icosahedron() {
    const double p = (1 + std::sqrt(5.0)) / 2;
    SurfaceMesh m;
    m.positions = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                   {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
    for (Vec3& v : m.positions) v.normalize();
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    m.density.assign(m.positions.size(), 1.0);
    return m;
}

/// Unit icosphere: each subdivision splits every triangle in four and
/// projects the new vertices to the sphere (symmetric under the icosahedral group).
inline SurfaceMesh icosphere(int subdivisions) {
    SurfaceMesh m = icosahedron();
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<int, int>, int> midpoint;
        auto middle = [&](int a, int b) {
            auto key = std::minmax(a, b);
            auto it = midpoint.find(key);
            if (it != midpoint.end()) return it->second;
            m.positions.push_back((m.positions[a] + m.positions[b]).normalized());
            return midpoint[key] = static_cast<int>(m.positions.size()) - 1;
        };
        std::vector<Triangle> next;
        for (const Triangle& t : m.triangles) {
            int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
            next.push_back({t[0], ab, ca});
            next.push_back({t[1], bc, ab});
            next.push_back({t[2], ca, bc});
            next.push_back({ab, bc, ca});
        }
        m.triangles = next;
    }
    m.density.assign(m.positions.size(), 1.0);
    return m;
}

/// An open, bumpy height field over [0,1]^2 with cells x cells quads.
inline SurfaceMesh bumpy_grid(int cells) {
    SurfaceMesh m;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            double x = double(i) / cells, y = double(j) / cells;
            m.positions.emplace_back(x, y, 0.15 * std::sin(3 * x) * std::cos(2 * y));
        }
    auto id = [&](int i, int j) { return j * (cells + 1) + i; };
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    m.density.assign(m.positions.size(), 1.0);
    return m;
}

/// A torus around the z axis: tube radius r, centre-line radius R, u x v quads.
/// The grid angles are jittered by up to `jitter` steps (the points stay on
/// the torus): an exact grid has cyclic quads, a degenerate Delaunay case.
inline SurfaceMesh torus(double R, double r, int u, int v, double jitter = 0.2) {
    SurfaceMesh m;
    const double pi = 3.14159265358979323846;
    std::mt19937 engine(17);
    std::uniform_real_distribution<double> shake(-jitter, jitter);
    for (int i = 0; i < u; ++i)
        for (int j = 0; j < v; ++j) {
            double a = 2 * pi * (i + shake(engine)) / u, b = 2 * pi * (j + shake(engine)) / v;
            m.positions.emplace_back((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
        }
    auto id = [&](int i, int j) { return (i % u) * v + (j % v); };
    for (int i = 0; i < u; ++i)
        for (int j = 0; j < v; ++j) {
            m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    m.density.assign(m.positions.size(), 1.0);
    return m;
}

/// A flat rectangle [0,width] x [0,height] (z = 0) in 2 triangles.
inline SurfaceMesh rectangle(double width, double height) {
    SurfaceMesh m;
    m.positions = {Vec3(0, 0, 0), Vec3(width, 0, 0), Vec3(width, height, 0), Vec3(0, height, 0)};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.density.assign(4, 1.0);
    return m;
}

/// Two disjoint pieces: an icosphere and a grid beside it.
inline SurfaceMesh two_components() {
    SurfaceMesh a = icosphere(1), b = bumpy_grid(4);
    int offset = a.vertex_count();
    for (Vec3 p : b.positions) a.positions.push_back(p + Vec3(1.5, -0.5, 0.2));
    for (Triangle t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    a.density.assign(a.positions.size(), 1.0);
    return a;
}

/// The unit cube, each face a k x k grid of quads split into triangles.
inline SurfaceMesh cube(int k) {
    SurfaceMesh m;
    std::map<std::array<long, 3>, int> index;
    auto vertex = [&](Vec3 p) {
        std::array<long, 3> key{std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6)};
        auto [it, fresh] = index.emplace(key, m.vertex_count());
        if (fresh) m.positions.push_back(p);
        return it->second;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            auto point = [&](int i, int j) {
                Vec3 p;
                p[axis] = side;
                p[u] = double(i) / k;
                p[v] = double(j) / k;
                return vertex(p);
            };
            for (int i = 0; i < k; ++i)
                for (int j = 0; j < k; ++j) {
                    int a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
                    if (side == 0) std::swap(b, d);  // every face turns outward
                    m.triangles.push_back({a, b, c});
                    m.triangles.push_back({a, c, d});
                }
        }
    m.density.assign(m.positions.size(), 1.0);
    return m;
}

/// Random density in [0.5, 2] per vertex.
inline void randomize_density(SurfaceMesh& mesh, unsigned seed) {
    std::mt19937 engine(seed);
    std::uniform_real_distribution<double> u(0.5, 2.0);
    for (double& rho : mesh.density) rho = u(engine);
}

}  // namespace ccbn::test
