#include "remesh/restricted_triangulation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <numeric>

#include "mesh/mesh_edges.h"
#include "remesh/facing_power_diagram.h"
#include "rpd/polygon_integrals.h"
#include "spatial/surface_projector.h"
#include "util/disjoint_sets.h"

namespace ccbn {
namespace {

/// One cell's view of a meeting point: the three sites in increasing order,
/// whether the cell saw them turning that way (+1) or the other (-1), and
/// whether it saw it from its main component.
struct MeetingVote {
    std::array<int, 3> sites;
    int turn;
    bool main;
    bool operator<(const MeetingVote& o) const { return sites < o.sites; }
};

// A rotation keeps the turn; putting the two last in order may reverse it.
MeetingVote vote_for(int s, int a, int b, bool main) {
    std::array<int, 3> t{s, a, b};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    if (t[1] < t[2]) return {t, +1, main};
    return {{t[0], t[2], t[1]}, -1, main};
}

double piece_area(const RestrictedPowerDiagram& rpd, const CellPiece& piece) {
    return polygon_area(rpd.piece_points.data() + piece.first_vertex, piece.vertex_count);
}

// Per piece: is it in its cell's main component? Pieces of one cell in two
// triangles that share an edge are joined; the main component is the one
// on the point's own triangle, or the largest when the point's triangle
// holds none of its cell (a weight can push a cell off its point).
std::vector<char> main_component_pieces(const SurfaceMesh& mesh, const RestrictedPowerDiagram& rpd,
                                        const std::vector<Vec3>& points, int& cells_in_pieces) {
    const int count = static_cast<int>(rpd.pieces.size());
    std::vector<std::vector<int>> pieces_in(mesh.triangle_count());
    for (int k = 0; k < count; ++k) pieces_in[rpd.pieces[k].triangle].push_back(k);
    DisjointSets component(count);
    for (const auto& [edge, triangles] : edge_triangles(mesh))
        for (size_t x = 0; x < triangles.size(); ++x)
            for (size_t y = x + 1; y < triangles.size(); ++y)
                for (int p : pieces_in[triangles[x]])
                    for (int q : pieces_in[triangles[y]])
                        if (rpd.pieces[p].site == rpd.pieces[q].site) component.join(p, q);

    const SurfaceProjector projector(mesh);
    const std::vector<SurfacePoint> located = projector.closest_all(points);
    const int n = static_cast<int>(points.size());
    std::vector<int> main(n, -1), first_root(n, -1);
    std::vector<double> best_area(n, -1);
    std::vector<char> split(n, 0);
    for (int k = 0; k < count; ++k) {
        const int s = rpd.pieces[k].site, root = component.find(k);
        if (first_root[s] < 0) first_root[s] = root;
        else if (first_root[s] != root) split[s] = 1;
        if (rpd.pieces[k].triangle == located[s].triangle) main[s] = root, best_area[s] = INFINITY;
    }
    // Cells whose point's triangle holds none of them: their largest component.
    std::vector<double> component_area(count, 0.0);
    for (int k = 0; k < count; ++k)
        if (main[rpd.pieces[k].site] < 0) component_area[component.find(k)] += piece_area(rpd, rpd.pieces[k]);
    for (int k = 0; k < count; ++k) {
        const int s = rpd.pieces[k].site, root = component.find(k);
        if (best_area[s] != INFINITY && component_area[root] > best_area[s]) best_area[s] = component_area[root], main[s] = root;
    }
    cells_in_pieces = static_cast<int>(std::count(split.begin(), split.end(), 1));
    std::vector<char> in_main(count);
    for (int k = 0; k < count; ++k) in_main[k] = component.find(k) == main[rpd.pieces[k].site];
    return in_main;
}

// Walking a piece (counter-clockwise seen from the mesh triangle's normal),
// the vertex between edge k-1 (across it: site a) and edge k (site b) has
// the cells s, a, b around it counter-clockwise: the triangle (s, a, b).
std::vector<MeetingVote> meeting_votes(const RestrictedPowerDiagram& rpd, const std::vector<char>& in_main) {
    std::vector<MeetingVote> votes;
    for (size_t k = 0; k < rpd.pieces.size(); ++k) {
        const CellPiece& piece = rpd.pieces[k];
        const int* label = rpd.piece_edge_labels.data() + piece.first_vertex;
        for (int v = 0; v < piece.vertex_count; ++v) {
            const int a = label[v == 0 ? piece.vertex_count - 1 : v - 1];
            const int b = label[v];
            if (a >= 0 && b >= 0 && a != b) votes.push_back(vote_for(piece.site, a, b, in_main[k]));
        }
    }
    return votes;
}

}  // namespace

RestrictedTriangulation restricted_triangulation(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                                 const std::vector<double>& weights, const FeatureCurves& features) {
    const RestrictedPowerDiagram rpd = facing_power_diagram(mesh, points, weights, features);
    RestrictedTriangulation rrt;
    rrt.capacity = compute_restricted_power_diagram(mesh, points, weights).capacity;
    std::vector<MeetingVote> votes = meeting_votes(rpd, main_component_pieces(mesh, rpd, points, rrt.cells_in_pieces));
    std::sort(votes.begin(), votes.end());  // the input order fixes the result, threads or not

    rrt.meeting_points = static_cast<int>(votes.size());
    for (size_t first = 0; first < votes.size();) {
        size_t last = first;
        int turn = 0, main = 0;
        for (; last < votes.size() && votes[last].sites == votes[first].sites; ++last)
            turn += votes[last].turn, main += votes[last].main;
        const std::array<int, 3>& t = votes[first].sites;
        const int seen = static_cast<int>(last - first);
        first = last;
        if (main < seen) {
            ++rrt.off_main;
            continue;
        }
        if (seen < 2) {
            ++rrt.outvoted;
            continue;
        }
        const bool agreed = std::abs(turn) == seen;
        if (!agreed) ++rrt.split_orientation;
        rrt.triangles.push_back({turn >= 0 ? Triangle{t[0], t[1], t[2]} : Triangle{t[0], t[2], t[1]}, seen, agreed});
    }
    return rrt;
}

}  // namespace ccbn
