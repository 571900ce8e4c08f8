#pragma once
// Clips mesh triangles into the power cells that reach them.
//
// Which cells: every corner's owner is exact (power tree), and the cells met
// in a convex triangle form a connected adjacency graph, so a breadth-first
// walk over the bisector edges from the corner owners finds them all.
//
// Each cell's piece: the triangle clipped by the bisectors with candidate
// sites, in one of three ways (RpdOptions::search):
//  - power tree (the default): the sites whose lower bound of power over the
//    triangle is below an upper bound of the power envelope there (see
//    triangle_bound), by increasing bound, until the next bound exceeds the
//    piece's largest power: no later site can cut it; or, where a triangle
//    has many candidates of similar weights, nearest the cell's site first,
//    until no bucket of them left is near enough to cut the piece
//    (candidate_grid.h);
//  - lifted k-NN: the site's 4D neighbours, nearest first. A neighbour j at
//    lifted distance d_j >= 2 max_{v in piece} |lift(v) - lift_s| cannot cut
//    the piece (|lift(x) - lift_j| >= d_j - |lift(x) - lift_s|), nor can any
//    farther site (Geogram's security radius); if the stored neighbourhood
//    runs out first, a wider search runs;
//  - regular triangulation: the exact power neighbours, all of them.
#include <vector>

#include "rpd/candidate_grid.h"
#include "rpd/clip_polygon.h"
#include "rpd/power_tree.h"
#include "rpd/site_neighbourhoods.h"

namespace ccbn {

struct PieceRecord {
    int site;
    double mass;
    Vec3 first_moment;
    double energy;
    int first_point;  ///< into TriangleBatch::points, when geometry is kept
    int point_count;
};

struct HessianRecord {
    int i;  ///< i < j
    int j;
    double hessian;
    Vec3 bisector_moment;
};

/// The output of a run of triangles, in triangle order.
struct TriangleBatch {
    std::vector<PieceRecord> pieces;
    std::vector<int> piece_triangle;
    std::vector<HessianRecord> hessian;
    std::vector<Vec3> points;
    std::vector<int> labels;
    int fallbacks = 0;
};

struct ClipContext {
    const SurfaceMesh& mesh;
    const std::vector<Vec3>& positions;  ///< the mesh's vertices in the frame of `sites`
    const std::vector<Vec3>& sites;
    const std::vector<double>& weights;
    const LiftedSites* lifted;  ///< the lifted k-NN search only
    const SiteNeighbourhoods& neighbourhoods;
    const std::vector<int>& vertex_owner;
    bool keep_geometry;
    double min_edge_length;  ///< shorter bisector edges are treated as contacts
    const PowerTree* power_tree = nullptr;  ///< set: candidates from the tree, not the neighbourhoods
};

class TriangleClipper {
public:
    explicit TriangleClipper(const ClipContext& context) : ctx_(context) {}
    TriangleClipper(const TriangleClipper&) = delete;  // front_ and back_ point into buffers_
    TriangleClipper& operator=(const TriangleClipper&) = delete;
    /// Clips the given triangles, in this order (best close along the surface).
    void clip_run(const int* triangles, int count, TriangleBatch& out);

private:
    /// A cell to clip, with sites likely to be its neighbours (or -1): the
    /// site whose piece found it, and the two across that piece's edges
    /// beside the one they share.
    struct Discovered {
        int site;
        int hints[3];
    };
    /// Clips triangle t, the `slot`-th of the current block.
    void clip(int t, int slot, TriangleBatch& out);
    bool single_owner(int t) const;  ///< one site owns all three corners
    void clip_cell(int t, const Discovered& cell, const Vec3& normal, TriangleBatch& out);
    /// Clips front_ by the neighbours of s in `order`; true once certified.
    bool clip_by_neighbours(int s, const int* order, int count, double radius);
    struct TriangleBound {
        Vec3 lo, hi;      ///< the triangle's bounding box
        double envelope;  ///< an upper bound of the power envelope over the triangle
    };
    TriangleBound triangle_bound(int t) const;
    /// Triangles that share one search of the power tree: consecutive in
    /// the surface's spatial order, so they lie close together.
    static constexpr int kBlockTriangles = 8;
    /// The bounds of the block's triangles that need clipping, and the
    /// tree's leaves that may own part of any of them (into block_leaves_).
    void gather_block_candidates(const int* triangles, int count);
    /// The block's sites that may own part of the triangle with bound b and
    /// the given normal (into candidates_ and candidate_grid_).
    void select_triangle_candidates(const TriangleBound& b, const Vec3& normal);
    /// Clips front_ by the triangle's candidates until none left can cut it (always exact).
    void clip_by_triangle_candidates(int s, const int* hints);
    /// The same with the candidates in candidate_grid_, nearest first; R^2 = r2.
    void clip_by_nearby_candidates(int s, const int* hints, double r2);
    /// Clips front_ by the bisector of s and j unless the ball test (R^2 =
    /// radius_squared, updated after a cut) rules j out; false once empty.
    bool clip_unless_far(int s, int j, double& radius_squared);
    double radius_squared(const Vec3& xs) const;  ///< R^2: front_'s largest squared distance from xs
    void record_piece(int t, int s, const Vec3& normal, const ClipPolygon& cell, TriangleBatch& out);
    bool visited(int s) const;
    double max_lifted_squared(int s) const;  ///< max over front_'s vertices of |lift(v) - lift_s|^2

    const ClipContext& ctx_;
    std::vector<int> visited_;
    std::vector<Discovered> queue_;
    std::vector<int> wide_;
    std::vector<double> wide_squared_;
    TriangleBound block_bounds_[kBlockTriangles];
    std::vector<int> block_leaves_;
    std::vector<std::pair<double, int>> candidates_;  ///< power tree: (lower bound over the triangle, site)
    /// The sorted candidates' sites and weights side by side, so that the
    /// ball test runs over a block of them without a branch (see
    /// clip_by_triangle_candidates).
    struct CandidateColumns {
        std::vector<double> x, y, z, w;  ///< of candidates_[k] at k
        void gather(const std::vector<std::pair<double, int>>& sorted, const std::vector<Vec3>& sites,
                    const std::vector<double>& weights);
    } columns_;
    static constexpr int kBallTestBlock = 8;
    /// From this many candidates on, a triangle's are bucketed: callgrind,
    /// one thread, 100K random sites on the elephant (5.6K triangles, about
    /// 200 candidates each): 11% fewer instructions than sorted; 250K on the
    /// 300K-face bunny (11 each): the same within 1.5%. 48 and 24 were no
    /// better on the first and worse on the second (measured before the
    /// weight spread test below).
    static constexpr int kGridCandidates = 96;
    /// Sites of weight w_j reach about sqrt(w_j - w_s) beyond a piece: with
    /// weights spread over more than a bucket's area, most buckets are in
    /// reach of most pieces, and the sorted scan, heaviest sites first, does
    /// better (callgrind: the weights of a camel weights-only run, 250K
    /// sites, 9% more instructions with buckets). 0.25 and 4 gave the same
    /// counts as 1 on both cases measured.
    static constexpr double kGridWeightSpread = 1.0;
    bool use_grid_ = false;  ///< the candidates are in candidate_grid_, not sorted in candidates_
    CandidateGrid candidate_grid_;
    std::vector<int> stack_;
    ClipPolygon buffers_[2];
    ClipPolygon* front_ = &buffers_[0];  ///< the piece being clipped
    ClipPolygon* back_ = &buffers_[1];
};

}  // namespace ccbn
