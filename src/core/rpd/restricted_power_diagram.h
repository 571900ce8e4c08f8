#pragma once
// The restricted power diagram (RPD) of weighted sites on a triangle mesh:
// every triangle is clipped exactly against the power cells that reach it.
// Provides per-cell capacity, moments, the weight Hessian (paper Theorem 6,
// NOTES.md) and, on request, the cell polygons for drawing.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

/// How the candidate neighbours of each cell are found (site_neighbourhoods.h).
enum class NeighbourSearch { Auto, LiftedKnn, RegularTriangulation, PowerTree };

struct RpdOptions {
    bool keep_geometry = false;  ///< store the cell polygons (for drawing)
    NeighbourSearch search = NeighbourSearch::Auto;  ///< Auto: lifted k-NN while weights are small
    int site_neighbours = 32;    ///< k of the lifted neighbourhoods
};

struct RpdTimings {
    double neighbourhoods = 0;  ///< kd-tree, vertex owners, site neighbourhoods (seconds)
    double clipping = 0;        ///< clipping and integration of the triangles
    double reduction = 0;       ///< summing the per-triangle results into cells
    double total() const { return neighbourhoods + clipping + reduction; }
};

/// Neighbouring cells i < j and H_ij = 1/2 sum_t (integral of rho along the
/// i/j bisector in t) / |proj_t(x_j - x_i)|, so that dm_i/dw_j = -H_ij.
/// M_ij is the same sum with rho x in place of rho; with it the capacities'
/// derivatives by the positions are dm_i/dx_j = 2 (H_ij x_j - M_ij) (CapCVT).
struct NeighbourPair {
    int i;
    int j;
    double hessian;
    Vec3 bisector_moment;
};

/// One convex piece of a cell inside one mesh triangle.
struct CellPiece {
    int site;
    int triangle;
    int first_vertex;  ///< into RestrictedPowerDiagram::piece_points
    int vertex_count;
};

struct RestrictedPowerDiagram {
    std::vector<double> capacity;      ///< m_i = integral of rho over cell i
    std::vector<Vec3> first_moment;    ///< integral of rho x over cell i
    std::vector<double> energy;        ///< integral of rho |x - x_i|^2 over cell i
    std::vector<int> valence;          ///< neighbours in the restricted regular triangulation
    std::vector<NeighbourPair> neighbours;  ///< each pair once, i < j, in an order fixed by the input

    std::vector<CellPiece> pieces;     ///< only with keep_geometry
    std::vector<Vec3> piece_points;
    std::vector<int> piece_edge_labels;  ///< neighbour site across edge k, or -1 on a triangle side

    RpdTimings timings;
    int certificate_fallbacks = 0;  ///< cells that needed a wider neighbour search
    NeighbourSearch search = NeighbourSearch::LiftedKnn;  ///< the one Auto chose

    int site_count() const { return static_cast<int>(capacity.size()); }
    double total_capacity() const;
    int empty_cells() const;
    /// Weighted barycenter b_i (the site itself for an empty cell).
    Vec3 barycenter(int i, const Vec3& site) const;
};

/// \pre sites.size() == weights.size() >= 1, all finite; the mesh validated.
RestrictedPowerDiagram compute_restricted_power_diagram(const SurfaceMesh& mesh, const std::vector<Vec3>& sites,
                                                        const std::vector<double>& weights,
                                                        const RpdOptions& options = {});

}  // namespace ccbn
