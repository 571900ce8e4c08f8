#pragma once
// How good a remesh is, against the mesh it came from: the same topology
// (manifold, components, boundary loops, genus), the shape of its triangles,
// its distance from the input, and how far each vertex's share of the
// surface is from the share its point was given.
#include <vector>

#include "features/feature_curves.h"
#include "remesh/hausdorff_distance.h"
#include "remesh/triangle_mesh_topology.h"
#include "remesh/triangle_quality.h"

namespace ccbn {

struct RemeshMeasures {
    SurfaceTopology input;
    SurfaceTopology output;
    TriangleQuality quality;
    HausdorffDistance hausdorff;
    double diagonal = 0;  ///< of the input's bounding box
    /// Each vertex's share of the surface is its point's cell: the largest
    /// |capacity - target| / target, targets scaled to the total capacity.
    double max_cell_deviation = 0;
    /// The remesh's own vertex areas (a third of each triangle at the vertex,
    /// times the input's density there, over their sum), against the same
    /// targets: how far the triangles are from the cells they stand for.
    double max_share_deviation = 0;
    double mean_share_deviation = 0;

    /// Feature curves (and boundary loops) as remesh edges: consecutive points
    /// along each curve joined by an edge, and a point at every corner.
    int feature_segments = 0;
    int feature_segments_kept = 0;
    int corners = 0;
    int corners_kept = 0;
    std::vector<Vec3> segments_missing;  ///< the middle of each segment that is not an edge

    /// Same manifold kind, components, boundary loops and genus as the input.
    bool topology_kept() const;
};

/// `targets`: each vertex's target capacity (any scale; empty: equal);
/// `capacity`: of each point's restricted power cell.
/// With no triangle (too few points), the distances are NaN.
RemeshMeasures measure_remesh(const SurfaceMesh& input, const std::vector<Vec3>& positions,
                              const std::vector<Triangle>& triangles, const std::vector<double>& targets,
                              const std::vector<double>& capacity, const FeatureCurves& features = {});

}  // namespace ccbn
