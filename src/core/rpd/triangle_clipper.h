#pragma once
// Clips one mesh triangle into the power cells that reach it.
//
// Completeness: the candidate sites come from a 4D neighbourhood (of the
// owner of a corner, or of the triangle's centroid) with a radius R that
// bounds every site left out. For a point x of the triangle and a left-out
// site j,  |lift(x) - lift_j| >= R - |lift(x) - center|,  so if
//   R - max_corner |lift(v) - center|  >=  sqrt(max_piece_vertex pow(v, owner) + W)
// no left-out site can win anywhere in the triangle (both sides bound convex
// functions by their values at polygon corners). Otherwise the search widens.
#include <vector>

#include "rpd/clip_polygon.h"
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
    const std::vector<Vec3>& sites;
    const std::vector<double>& weights;
    const LiftedSites& lifted;
    const SiteNeighbourhoods& neighbourhoods;
    const std::vector<int>& vertex_owner;
    bool keep_geometry;
    double min_edge_length;  ///< shorter bisector edges are treated as contacts
};

class TriangleClipper {
public:
    explicit TriangleClipper(const ClipContext& context) : ctx_(context) {}
    void clip(int t, TriangleBatch& out);

private:
    bool clip_with_candidates(int t, const Vec4& center, double radius, TriangleBatch& out);
    void clip_cell(int t, int s, const Vec3& normal, TriangleBatch& out);
    void record_piece(int t, int s, const Vec3& normal, const ClipPolygon& cell, TriangleBatch& out);
    void collect_corner_neighbourhood(int t);
    void collect_nearest_to_centroid(int t, int k, Vec4& center, double& radius);
    bool visited(int s) const;

    const ClipContext& ctx_;
    std::vector<int> candidates_;
    std::vector<int> visited_;
    std::vector<int> queue_;
    std::vector<double> squared_;
    ClipPolygon front_, back_;
    double max_piece_power_ = 0;  ///< max over piece vertices of pow(v, owner) + W
    double covered_area_ = 0;
};

}  // namespace ccbn
