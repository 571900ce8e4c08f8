#include "features/feature_snapping.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>

#include "spatial/hash_grid.h"
#include "spatial/point_tree.h"

namespace ccbn {
namespace {

struct Stretch {
    double length = 0;
    double mass = 0;
    Vec3 moment = Vec3::Zero();
    int first_edge = INT_MAX, last_edge = -1;  ///< of the curve's edges the cell covers (flattened)
};

/// The owners of segment a-b as (site, t_begin, t_end) runs, candidates given.
std::vector<std::tuple<int, double, double>> segment_owners(const Vec3& a, const Vec3& b, const std::vector<int>& candidates,
                                                            const std::vector<Vec3>& sites, const std::vector<double>& w) {
    // pow_i(t) - t^2 |b - a|^2 = c_i + s_i t, the same quadratic dropped for all.
    auto c = [&](int i) { return (a - sites[i]).squaredNorm() - w[i]; };
    auto s = [&](int i) { return -2 * (b - a).dot(sites[i] - a); };
    std::vector<std::tuple<int, double, double>> runs;
    double t = 0;
    int owner = *std::min_element(candidates.begin(), candidates.end(), [&](int i, int j) {
        return c(i) != c(j) ? c(i) < c(j) : s(i) < s(j);
    });
    while (t < 1) {
        double next_t = 1;
        int next_owner = -1;
        for (int j : candidates) {
            if (j == owner || s(j) >= s(owner)) continue;  // only lines falling faster can take over
            const double cross = (c(j) - c(owner)) / (s(owner) - s(j));
            if (cross > t && cross < next_t) next_t = cross, next_owner = j;
        }
        runs.emplace_back(owner, t, next_t);
        if (next_owner < 0) break;
        t = next_t;
        owner = next_owner;
    }
    return runs;
}

Vec3 closest_on_segment(const Vec3& a, const Vec3& b, const Vec3& p) {
    const Vec3 d = b - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return a + t * d;
}

/// The closest point to p on segments first .. last of the curve.
Vec3 closest_on_segments(const SurfaceMesh& mesh, const FeatureCurve& curve, const Vec3& p, size_t first, size_t last) {
    Vec3 best = mesh.positions[curve.vertices[first]];
    for (size_t k = first; k <= last && k + 1 < curve.vertices.size(); ++k) {
        Vec3 q = closest_on_segment(mesh.positions[curve.vertices[k]], mesh.positions[curve.vertices[k + 1]], p);
        if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    }
    return best;
}

}  // namespace

Vec3 closest_on_curve(const SurfaceMesh& mesh, const FeatureCurve& curve, const Vec3& p) {
    return closest_on_segments(mesh, curve, p, 0, curve.vertices.size());
}

FeatureTargets feature_targets(const SurfaceMesh& mesh, const FeatureCurves& curves, const RestrictedPowerDiagram& rpd,
                               const std::vector<Vec3>& sites, const std::vector<double>& weights, double min_stretch) {
    const int n = static_cast<int>(sites.size());
    std::vector<std::vector<int>> sites_in_triangle(mesh.triangle_count());
    for (const CellPiece& piece : rpd.pieces) sites_in_triangle[piece.triangle].push_back(piece.site);
    for (auto& list : sites_in_triangle) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    std::vector<std::map<int, Stretch>> stretch(n);  // per site: per curve
    std::vector<int> curve_start(curves.curves.size(), 0);  // first flattened edge of each curve
    for (size_t e = curves.edges.size(); e-- > 0;) curve_start[curves.edge_curve[e]] = int(e);
    std::map<int, int> corner_owner;                 // corner vertex -> site
    const auto is_corner = [&](int v) { return std::binary_search(curves.corners.begin(), curves.corners.end(), v); };
    for (size_t e = 0; e < curves.edges.size(); ++e) {
        const auto& candidates = sites_in_triangle[curves.edge_triangle[e]];
        if (candidates.empty()) continue;
        const int va = curves.edges[e][0], vb = curves.edges[e][1];
        const Vec3 &a = mesh.positions[va], &b = mesh.positions[vb];
        const double ra = mesh.density[va], rb = mesh.density[vb], length = (b - a).norm();
        auto runs = segment_owners(a, b, candidates, sites, weights);
        for (const auto& [site, t0, t1] : runs) {
            // Exact integrals of the linear density rho(t) and of rho(t) x(t) over [t0, t1].
            const double r0 = ra + t0 * (rb - ra), r1 = ra + t1 * (rb - ra);
            const Vec3 x0 = a + t0 * (b - a), x1 = a + t1 * (b - a);
            const double l = (t1 - t0) * length;
            Stretch& s = stretch[site][curves.edge_curve[e]];
            s.first_edge = std::min(s.first_edge, int(e)), s.last_edge = std::max(s.last_edge, int(e));
            s.length += l;
            s.mass += l * 0.5 * (r0 + r1);
            s.moment += l * ((2 * r0 + r1) * x0 + (r0 + 2 * r1) * x1) / 6.0;
        }
        if (is_corner(va) && !corner_owner.count(va)) corner_owner[va] = std::get<0>(runs.front());
        if (is_corner(vb) && !corner_owner.count(vb)) corner_owner[vb] = std::get<0>(runs.back());
    }
    // Candidates: corner owners first, then by stretch length, longest first.
    struct Candidate {
        int site;
        double priority;
        Vec3 target;
        double size;  ///< the cell's size sqrt(capacity / rho)
        bool corner;
    };
    std::vector<Candidate> candidates;
    std::vector<char> holds_corner(n, 0);
    for (const auto& [corner, site] : corner_owner) {
        if (holds_corner[site]) continue;  // one corner per point: the first in vertex order
        holds_corner[site] = 1;
        const double size = std::sqrt(std::max(rpd.capacity[site], 0.0) / mesh.density[corner]);
        candidates.push_back({site, INFINITY, mesh.positions[corner], size, true});
    }
    for (int i = 0; i < n; ++i) {
        if (stretch[i].empty() || holds_corner[i]) continue;
        auto best = std::max_element(stretch[i].begin(), stretch[i].end(),
                                     [](const auto& x, const auto& y) { return x.second.mass < y.second.mass; });
        const Stretch& s = best->second;
        if (s.mass <= 0) continue;
        // A cell that only grazes a curve keeps its point: snapping those too
        // would crowd the curve with points from both of its sides.
        const double size = std::sqrt(std::max(rpd.capacity[i], 0.0) / (s.mass / s.length));
        if (s.length < min_stretch * size) continue;
        // The barycentre lies near the stretch: its edges and one on each side.
        const int offset = curve_start[best->first];
        const size_t first = size_t(std::max(0, s.first_edge - offset - 1)), last = size_t(s.last_edge - offset + 1);
        candidates.push_back({i, s.length / size,
                              closest_on_segments(mesh, curves.curves[best->first], s.moment / s.mass, first, last), size,
                              false});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.priority > b.priority; });
    // Two points snapped onto one spot could not be told apart by any
    // weights: a candidate too close to an accepted target stays off the curve.
    FeatureTargets out;
    out.on_feature.assign(n, 0);
    out.target = sites;
    double largest_size = 0;
    for (const Candidate& c : candidates) largest_size = std::max(largest_size, c.size);
    // The accepted targets in a hash grid (a million points on curves would
    // make checking all of them quadratic).
    HashGrid<double> accepted(0.5 * largest_size);
    for (const Candidate& c : candidates) {
        const bool crowded = !c.corner && accepted.any_near(c.target, [&](const Vec3& target, double size) {
            return (target - c.target).norm() < 0.5 * std::max(size, c.size);
        });
        if (crowded) continue;
        accepted.add(c.target, c.size);
        out.on_feature[c.site] = 1;
        out.target[c.site] = c.target;
        out.corner_points += c.corner;
    }
    return out;
}

double largest_feature_gap(const SurfaceMesh& mesh, const FeatureCurves& curves, const std::vector<Vec3>& points,
                           double spacing, double tolerance) {
    // Each point against the segments next to the curve vertices near it (a
    // point within `tolerance` of a segment is within that plus the longest
    // segment of its ends): a kd-tree, not every point against every segment.
    std::vector<Vec3> vertices;
    std::vector<std::pair<int, int>> vertex_at;  // (curve, index along it)
    double longest = 0;
    for (size_t c = 0; c < curves.curves.size(); ++c) {
        const std::vector<int>& v = curves.curves[c].vertices;
        for (size_t k = 0; k < v.size(); ++k) {
            vertices.push_back(mesh.positions[v[k]]);
            vertex_at.push_back({int(c), int(k)});
            if (k + 1 < v.size()) longest = std::max(longest, (mesh.positions[v[k + 1]] - mesh.positions[v[k]]).norm());
        }
    }
    std::vector<std::vector<double>> at(curves.curves.size());  // arc length of each vertex
    for (size_t c = 0; c < curves.curves.size(); ++c) {
        const std::vector<int>& v = curves.curves[c].vertices;
        at[c].assign(v.size(), 0.0);
        for (size_t k = 1; k < v.size(); ++k) at[c][k] = at[c][k - 1] + (mesh.positions[v[k]] - mesh.positions[v[k - 1]]).norm();
    }
    std::vector<std::vector<double>> positions(curves.curves.size());  // arc lengths of the points on each curve
    if (!vertices.empty()) {
        const PointTree tree(vertices);
        for (const Vec3& p : points) {
            std::map<int, std::pair<int, double>> first_hit;  // per curve: (segment, arc length), the lowest segment
            for (const auto& [id, squared] : tree.within(p, tolerance + longest)) {
                const auto [c, k] = vertex_at[id];
                const std::vector<int>& v = curves.curves[c].vertices;
                for (int segment : {k - 1, k}) {
                    if (segment < 0 || segment + 1 >= int(v.size())) continue;
                    const Vec3 &a = mesh.positions[v[segment]], &b = mesh.positions[v[segment + 1]];
                    const Vec3 q = closest_on_segment(a, b, p);
                    if ((q - p).norm() > tolerance) continue;
                    auto it = first_hit.find(c);
                    if (it == first_hit.end() || segment < it->second.first)
                        first_hit[c] = {segment, at[c][segment] + (q - a).norm()};
                }
            }
            for (const auto& [c, hit] : first_hit) positions[c].push_back(hit.second);
        }
    }
    double largest = 0;
    for (size_t c = 0; c < curves.curves.size(); ++c) {
        const FeatureCurve& curve = curves.curves[c];
        std::vector<double>& on = positions[c];
        const double total = at[c].back();
        std::sort(on.begin(), on.end());
        if (on.empty()) {
            largest = std::max(largest, total / spacing);
            continue;
        }
        for (size_t k = 1; k < on.size(); ++k) largest = std::max(largest, (on[k] - on[k - 1]) / spacing);
        if (curve.closed) {
            largest = std::max(largest, (total - on.back() + on.front()) / spacing);
        } else {
            largest = std::max(largest, on.front() / spacing);
            largest = std::max(largest, (total - on.back()) / spacing);
        }
    }
    return largest;
}

}  // namespace ccbn
