#include "remesh/remesh_repair.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "mesh/mesh_topology.h"
#include "remesh/triangle_quality.h"
#include "util/disjoint_sets.h"

namespace ccbn {
namespace {

std::uint64_t directed_key(int a, int b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); }

Vec3 centroid(const std::vector<Vec3>& p, const Triangle& t) { return (p[t[0]] + p[t[1]] + p[t[2]]) / 3; }

Vec3 normal(const std::vector<Vec3>& p, const Triangle& t) { return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]); }

/// The triangles by their directed edges: the twin of a -> b is b -> a.
struct HalfEdges {
    std::unordered_map<std::uint64_t, int> triangle_of;
    explicit HalfEdges(const std::vector<Triangle>& triangles) {
        triangle_of.reserve(3 * triangles.size());
        for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
            for (int k = 0; k < 3; ++k) triangle_of[directed_key(triangles[t][k], triangles[t][(k + 1) % 3])] = t;
    }
    int find(int a, int b) const {
        auto it = triangle_of.find(directed_key(a, b));
        return it == triangle_of.end() ? -1 : it->second;
    }
};

// Step 1.
std::vector<Triangle> trusted_triangles(const std::vector<Vec3>& positions, const std::vector<DualTriangle>& dual,
                                        RemeshRepairs& repairs) {
    std::vector<int> order(dual.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        if (dual[x].agreed != dual[y].agreed) return dual[x].agreed;
        return dual[x].votes > dual[y].votes;
    });
    std::unordered_set<std::uint64_t> directed;
    std::unordered_map<std::uint64_t, int> uses;
    std::vector<Triangle> kept;
    for (int d : order) {
        const Triangle& t = dual[d].corners;
        bool fits = true;
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            if (directed.count(directed_key(a, b)) || uses[undirected_edge_key(a, b)] >= 2) fits = false;
        }
        if (!fits) {
            ++repairs.left_out;
            repairs.log.push_back({"left out a triangle that would make an edge non-manifold", centroid(positions, t)});
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            directed.insert(directed_key(t[k], t[(k + 1) % 3]));
            ++uses[undirected_edge_key(t[k], t[(k + 1) % 3])];
        }
        kept.push_back(t);
    }
    return kept;
}

// Step 2, one round: false when every vertex has one fan.
bool drop_extra_fans(const std::vector<Vec3>& positions, std::vector<Triangle>& triangles, RemeshRepairs& repairs) {
    const int n = static_cast<int>(triangles.size());
    const HalfEdges halves(triangles);
    DisjointSets fan(3 * n);  // corner 3 t + k
    auto corner = [&](int t, int v) {
        for (int k = 0; k < 3; ++k)
            if (triangles[t][k] == v) return 3 * t + k;
        return -1;
    };
    for (int t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
            const int u = halves.find(b, a);
            if (u < 0) continue;
            fan.join(corner(t, a), corner(u, a));
            fan.join(corner(t, b), corner(u, b));
        }
    // Per vertex: its fans' sizes; the largest one (the first on a tie) stays.
    std::unordered_map<int, std::unordered_map<int, int>> fans;
    for (int c = 0; c < 3 * n; ++c) ++fans[triangles[c / 3][c % 3]][fan.find(c)];
    std::vector<char> drop(n, 0);
    for (int c = 0; c < 3 * n; ++c) {
        const auto& around = fans[triangles[c / 3][c % 3]];
        if (around.size() < 2) continue;
        int best = -1, best_size = 0;
        for (const auto& [root, size] : around)
            if (size > best_size || (size == best_size && root < best)) best = root, best_size = size;
        if (fan.find(c) != best) drop[c / 3] = 1;
    }
    std::vector<Triangle> kept;
    for (int t = 0; t < n; ++t) {
        if (!drop[t]) {
            kept.push_back(triangles[t]);
            continue;
        }
        ++repairs.fan_triangles;
        repairs.log.push_back({"left out a triangle of a second fan around a vertex", centroid(positions, triangles[t])});
    }
    const bool changed = kept.size() != triangles.size();
    triangles = std::move(kept);
    return changed;
}

// Each boundary half-edge a -> b in order around its loop; after step 2 a
// vertex has at most one boundary edge leaving it.
std::vector<std::vector<int>> boundary_loops(const std::vector<Triangle>& triangles) {
    const HalfEdges halves(triangles);
    std::unordered_map<int, int> next;
    std::vector<int> starts;
    for (const Triangle& t : triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            if (halves.find(b, a) < 0) next[a] = b, starts.push_back(a);
        }
    std::sort(starts.begin(), starts.end());
    std::unordered_set<int> seen;
    std::vector<std::vector<int>> loops;
    for (int s : starts) {
        if (seen.count(s)) continue;
        std::vector<int> loop;
        for (int v = s; !seen.count(v) && next.count(v); v = next[v]) {
            seen.insert(v);
            loop.push_back(v);
        }
        loops.push_back(loop);
    }
    return loops;
}

// A hole of three points on one line (a curve's point m missing from the
// edge u -> v of the triangle (u, v, x) across the curve) is closed by
// splitting that triangle at m into (u, m, x) and (m, v, x), not by a
// triangle of no area. Appends (m, v, x) to `triangles`; false if the hole
// is not straight.
bool split_for_straight_hole(const std::vector<Vec3>& p, const std::vector<int>& loop, const HalfEdges& halves,
                             std::vector<Triangle>& triangles) {
    int k = 0;  // the loop's longest edge: loop[k] -> loop[k + 1]
    double longest = 0;
    for (int i = 0; i < 3; ++i) {
        const double length = (p[loop[(i + 1) % 3]] - p[loop[i]]).squaredNorm();
        if (length > longest) longest = length, k = i;
    }
    const int u = loop[k], v = loop[(k + 1) % 3], m = loop[(k + 2) % 3];
    if ((p[v] - p[u]).cross(p[m] - p[u]).squaredNorm() > 1e-18 * longest * longest) return false;
    const int t = halves.find(u, v);
    if (t < 0) return false;
    const Triangle old = triangles[t];
    int x = -1;
    for (int w : old)
        if (w != u && w != v) x = w;
    triangles[t] = {u, m, x};
    triangles.push_back({m, v, x});
    return true;
}

// The triangulation of a hole whose worst triangle is best (Klincsek's
// dynamic program, O(k^3)): a triangle's score is its smallest angle, less
// 180 degrees if it faces against the hole's rim (`around`); a diagonal
// that is an edge already is not allowed. Triangles turn against the loop.
bool best_triangulation(const std::vector<Vec3>& p, const std::vector<int>& loop,
                        const std::unordered_set<std::uint64_t>& edges, const Vec3& around, std::vector<Triangle>& out) {
    const int k = static_cast<int>(loop.size());
    std::vector<double> score(k * k, -INFINITY);
    std::vector<int> split(k * k, -1);
    auto at = [k](int i, int j) { return i * k + j; };
    for (int i = 0; i + 1 < k; ++i) score[at(i, i + 1)] = INFINITY;
    auto quality = [&](int i, int m, int j) {
        const int a = loop[i], b = loop[m], c = loop[j];
        const double angle = smallest_angle(p[a], p[b], p[c]);
        return normal(p, {c, b, a}).dot(around) > 0 ? angle : angle - 180;
    };
    for (int span = 2; span < k; ++span)
        for (int i = 0; i + span < k; ++i) {
            const int j = i + span;
            if (!(i == 0 && j == k - 1) && edges.count(undirected_edge_key(loop[i], loop[j]))) continue;
            for (int m = i + 1; m < j; ++m) {
                const double value = std::min({score[at(i, m)], score[at(m, j)], quality(i, m, j)});
                if (value > score[at(i, j)]) score[at(i, j)] = value, split[at(i, j)] = m;
            }
        }
    if (split[at(0, k - 1)] < 0) return false;
    std::vector<std::pair<int, int>> stack = {{0, k - 1}};
    while (!stack.empty()) {
        const auto [i, j] = stack.back();
        stack.pop_back();
        if (j - i < 2) continue;
        const int m = split[at(i, j)];
        out.push_back({loop[j], loop[m], loop[i]});
        stack.push_back({i, m});
        stack.push_back({m, j});
    }
    return true;
}

// Step 3 for one loop a0 -> a1 -> ...: an ear at b between a and c is the
// triangle (c, b, a), the other way round from the loop, so that its edges
// pair with the loop's; it must not duplicate an edge, and should face the
// way its neighbours do. A hole (no `boundary`) is triangulated at once by
// best_triangulation. With `boundary`, only the loop's vertices off the
// input's boundary are cut off, until the loop runs along the boundary
// alone (a point that reached the boundary between two boundary points).
bool close_hole(const std::vector<Vec3>& p, std::vector<int> loop, std::vector<Triangle>& triangles,
                std::unordered_set<std::uint64_t>& edges, RemeshRepairs& repairs, const std::vector<char>* boundary) {
    auto off_boundary = [&](int v) { return !boundary || !(*boundary)[v]; };
    const HalfEdges halves(triangles);
    auto facing = [&](int a, int b) {  // the normal of the triangle on the loop's edge a -> b
        const int t = halves.find(a, b);
        return t < 0 ? Vec3(Vec3::Zero()) : normal(p, triangles[t]);
    };
    std::vector<Triangle> added;
    if (!boundary && loop.size() > 3 && loop.size() <= 200) {
        Vec3 around = Vec3::Zero();
        for (size_t k = 0; k < loop.size(); ++k) around += facing(loop[k], loop[(k + 1) % loop.size()]);
        if (!best_triangulation(p, loop, edges, around, added)) return false;
        for (const Triangle& t : added)
            for (int j = 0; j < 3; ++j) edges.insert(undirected_edge_key(t[j], t[(j + 1) % 3]));
        triangles.insert(triangles.end(), added.begin(), added.end());
        repairs.hole_triangles += static_cast<int>(added.size());
        return true;
    }
    while (loop.size() > 3 && std::any_of(loop.begin(), loop.end(), off_boundary)) {
        const int m = static_cast<int>(loop.size());
        int best = -1;
        double best_score = -INFINITY;
        for (int i = 0; i < m; ++i) {
            const int a = loop[(i + m - 1) % m], b = loop[i], c = loop[(i + 1) % m];
            if (!off_boundary(b) || a == c || edges.count(undirected_edge_key(a, c))) continue;
            const Vec3 n = normal(p, {c, b, a});
            const bool agrees = n.dot(facing(a, b) + facing(b, c)) > 0;
            const double score = smallest_angle(p[a], p[b], p[c]) - (agrees ? 0 : 180);
            if (score > best_score) best = i, best_score = score;
        }
        if (best < 0) return false;
        const int a = loop[(best + m - 1) % m], b = loop[best], c = loop[(best + 1) % m];
        added.push_back({c, b, a});
        edges.insert(undirected_edge_key(a, c));
        loop.erase(loop.begin() + best);
    }
    if (loop.size() == 3 && !boundary) {
        if (!split_for_straight_hole(p, loop, halves, triangles)) added.push_back({loop[2], loop[1], loop[0]});
        else added.push_back(triangles.back()), triangles.pop_back();
    }
    triangles.insert(triangles.end(), added.begin(), added.end());
    repairs.hole_triangles += static_cast<int>(added.size());
    return true;
}

void close_holes(const std::vector<Vec3>& p, const std::vector<char>& on_boundary, std::vector<Triangle>& triangles,
                 RemeshRepairs& repairs) {
    std::unordered_set<std::uint64_t> edges;
    for (const Triangle& t : triangles)
        for (int k = 0; k < 3; ++k) edges.insert(undirected_edge_key(t[k], t[(k + 1) % 3]));
    for (const std::vector<int>& loop : boundary_loops(triangles)) {
        const auto on = [&](int v) { return on_boundary[v] != 0; };
        if (std::all_of(loop.begin(), loop.end(), on)) continue;
        const bool along_boundary = std::any_of(loop.begin(), loop.end(), on);
        Vec3 middle = Vec3::Zero();
        for (int v : loop) middle += p[v];
        middle /= static_cast<double>(loop.size());
        const std::string size = std::to_string(loop.size());
        if (loop.size() >= 3 && close_hole(p, loop, triangles, edges, repairs, along_boundary ? &on_boundary : nullptr)) {
            ++repairs.holes_closed;
            if (loop.size() > 4) ++repairs.large_holes;
            repairs.log.push_back({along_boundary ? "brought a boundary loop of " + size + " edges onto its boundary points"
                                                  : "closed a hole of " + size + " edges",
                                   middle, loop.size() > 4});
        } else {
            ++repairs.holes_left_open;
            repairs.log.push_back({"could not close a hole of " + size + " edges", middle});
        }
    }
}

// Step 4: into the triangle with the nearest centroid, split in three.
void insert_isolated_vertices(const std::vector<Vec3>& p, std::vector<Triangle>& triangles, RemeshRepairs& repairs) {
    std::vector<char> used(p.size(), 0);
    for (const Triangle& t : triangles)
        for (int v : t) used[v] = 1;
    for (int v = 0; v < static_cast<int>(p.size()); ++v) {
        if (used[v] || triangles.empty()) continue;
        int nearest = 0;
        double best = INFINITY;
        for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
            const double d = (centroid(p, triangles[t]) - p[v]).squaredNorm();
            if (d < best) best = d, nearest = t;
        }
        const Triangle t = triangles[nearest];
        triangles[nearest] = {t[0], t[1], v};
        triangles.push_back({t[1], t[2], v});
        triangles.push_back({t[2], t[0], v});
        ++repairs.vertices_inserted;
        repairs.log.push_back({"put a vertex that no triangle had into the nearest triangle", p[v]});
    }
}

// Step 5: an edge of a triangle the repairs made, between the triangles
// (a, b, c) and (b, a, d), becomes c-d when that raises the smaller of
// their smallest angles and the two new triangles still face the old ones'
// way and not against each other (no fold), unless a-b runs along a curve.
// Passes until none flips.
void flip_made_triangles(const std::vector<Vec3>& p, const std::vector<char>& on_curve, size_t first_made,
                         std::vector<Triangle>& triangles, RemeshRepairs& repairs) {
    auto worst = [&](const Triangle& t) { return smallest_angle(p[t[0]], p[t[1]], p[t[2]]); };
    auto unit = [&](const Triangle& t) {
        const Vec3 n = normal(p, t);
        return n.norm() > 0 ? Vec3(n.normalized()) : Vec3(Vec3::Zero());
    };
    std::vector<char> made(triangles.size(), 0);
    for (size_t t = first_made; t < triangles.size(); ++t) made[t] = 1;
    for (int pass = 0; pass < 20; ++pass) {
        HalfEdges halves(triangles);
        std::unordered_set<std::uint64_t> edges;
        for (const Triangle& t : triangles)
            for (int k = 0; k < 3; ++k) edges.insert(undirected_edge_key(t[k], t[(k + 1) % 3]));
        bool flipped = false;
        for (size_t t1 = 0; t1 < triangles.size(); ++t1) {
            if (!made[t1]) continue;
            for (int k = 0; k < 3; ++k) {
                const Triangle T1 = triangles[t1];
                const int a = T1[k], b = T1[(k + 1) % 3], c = T1[(k + 2) % 3];
                const int t2 = halves.find(b, a);
                if (t2 < 0 || (on_curve[a] && on_curve[b])) continue;
                const Triangle T2 = triangles[t2];
                int d = -1;
                for (int v : T2)
                    if (v != a && v != b) d = v;
                if (d < 0 || d == c || edges.count(undirected_edge_key(c, d))) continue;
                const Triangle N1{c, a, d}, N2{d, b, c};
                const Vec3 old_facing = unit(T1) + unit(T2);
                if (unit(N1).dot(old_facing) <= 0 || unit(N2).dot(old_facing) <= 0 || unit(N1).dot(unit(N2)) < 0.5) continue;
                if (std::min(worst(N1), worst(N2)) <= std::min(worst(T1), worst(T2)) + 1e-9) continue;
                triangles[t1] = N1;
                triangles[t2] = N2;
                made[t2] = 1;
                edges.erase(undirected_edge_key(a, b));
                edges.insert(undirected_edge_key(c, d));
                for (int j = 0; j < 3; ++j) {
                    halves.triangle_of.erase(directed_key(T1[j], T1[(j + 1) % 3]));
                    halves.triangle_of.erase(directed_key(T2[j], T2[(j + 1) % 3]));
                }
                for (int j = 0; j < 3; ++j) {
                    halves.triangle_of[directed_key(N1[j], N1[(j + 1) % 3])] = static_cast<int>(t1);
                    halves.triangle_of[directed_key(N2[j], N2[(j + 1) % 3])] = t2;
                }
                ++repairs.flips;
                flipped = true;
            }
        }
        if (!flipped) break;
    }
}

}  // namespace

std::vector<Triangle> repaired_triangulation(const std::vector<Vec3>& positions,
                                             const std::vector<DualTriangle>& dual,
                                             const std::vector<char>& on_boundary, const std::vector<char>& on_curve,
                                             RemeshRepairs& repairs) {
    const std::vector<char> none(positions.size(), 0);
    const std::vector<char>& boundary = on_boundary.empty() ? none : on_boundary;
    const std::vector<char>& curve = on_curve.empty() ? none : on_curve;
    std::vector<Triangle> triangles = trusted_triangles(positions, dual, repairs);
    while (drop_extra_fans(positions, triangles, repairs)) {
    }
    const size_t first_made = triangles.size();
    close_holes(positions, boundary, triangles, repairs);
    insert_isolated_vertices(positions, triangles, repairs);
    flip_made_triangles(positions, curve, first_made, triangles, repairs);
    return triangles;
}

}  // namespace ccbn
