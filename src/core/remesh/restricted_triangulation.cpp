#include "remesh/restricted_triangulation.h"

#include <algorithm>
#include <array>

#include "rpd/restricted_power_diagram.h"

namespace ccbn {
namespace {

/// One cell's view of a meeting point: the three sites in increasing order
/// and whether the cell saw them turning that way (+1) or the other (-1).
struct MeetingVote {
    std::array<int, 3> sites;
    int turn;
    bool operator<(const MeetingVote& o) const { return sites < o.sites; }
};

// A rotation keeps the turn; putting the two last in order may reverse it.
MeetingVote vote_for(int s, int a, int b) {
    std::array<int, 3> t{s, a, b};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    if (t[1] < t[2]) return {t, +1};
    return {{t[0], t[2], t[1]}, -1};
}

// Walking a piece (counter-clockwise seen from the mesh triangle's normal),
// the vertex between edge k-1 (across it: site a) and edge k (site b) has
// the cells s, a, b around it counter-clockwise: the triangle (s, a, b).
std::vector<MeetingVote> meeting_votes(const RestrictedPowerDiagram& rpd) {
    std::vector<MeetingVote> votes;
    for (const CellPiece& piece : rpd.pieces) {
        const int* label = rpd.piece_edge_labels.data() + piece.first_vertex;
        for (int k = 0; k < piece.vertex_count; ++k) {
            const int a = label[k == 0 ? piece.vertex_count - 1 : k - 1];
            const int b = label[k];
            if (a >= 0 && b >= 0 && a != b) votes.push_back(vote_for(piece.site, a, b));
        }
    }
    return votes;
}

}  // namespace

RestrictedTriangulation restricted_triangulation(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                                 const std::vector<double>& weights) {
    RpdOptions options;
    options.keep_geometry = true;
    const RestrictedPowerDiagram rpd = compute_restricted_power_diagram(mesh, points, weights, options);
    std::vector<MeetingVote> votes = meeting_votes(rpd);
    std::sort(votes.begin(), votes.end());  // the input order fixes the result, threads or not

    RestrictedTriangulation rrt;
    rrt.positions = points;
    rrt.meeting_points = static_cast<int>(votes.size());
    for (size_t first = 0; first < votes.size();) {
        size_t last = first;
        int turn = 0;
        for (; last < votes.size() && votes[last].sites == votes[first].sites; ++last) turn += votes[last].turn;
        const std::array<int, 3>& t = votes[first].sites;
        const int seen = static_cast<int>(last - first);
        first = last;
        if (seen < 2) {
            ++rrt.outvoted;
            continue;
        }
        if (std::abs(turn) != seen) ++rrt.split_orientation;
        rrt.triangles.push_back(turn >= 0 ? Triangle{t[0], t[1], t[2]} : Triangle{t[0], t[2], t[1]});
    }
    return rrt;
}

}  // namespace ccbn
