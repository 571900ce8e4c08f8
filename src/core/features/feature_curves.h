#pragma once
// Sharp feature curves of a mesh (paper Section 5, "Feature Preserving"):
// feature edges found by dihedral angle or read from a file, chained into
// curves that run between corners (vertices where curves meet, end, or turn
// sharply) or close on themselves.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct FeatureCurve {
    std::vector<int> vertices;  ///< in order along the curve; closed: first == last
    bool closed = false;
};

struct FeatureCurves {
    std::vector<FeatureCurve> curves;
    std::vector<int> corners;          ///< mesh vertices
    std::vector<int> edge_triangle;    ///< per curve edge (flattened over curves): a triangle holding it
    std::vector<int> edge_curve;       ///< per flattened edge: its curve
    std::vector<std::array<int, 2>> edges;  ///< flattened edges (mesh vertex pairs)
    bool empty() const { return edges.empty(); }
};

/// Edges whose two triangles' normals differ by more than `angle_degrees`.
FeatureCurves detect_feature_curves(const SurfaceMesh& mesh, double angle_degrees = 60);
/// Edges from a text file of vertex index pairs "i j" per line.
/// \throw InputError naming the file (unreadable, malformed, out of range, not a mesh edge).
FeatureCurves read_feature_curves(const SurfaceMesh& mesh, const std::string& path, double corner_angle = 60);

/// Edges given as vertex index pairs; `where(k)` starts the message about
/// pair k ("line 3: "). \throw InputError naming `source` (out of range, not a mesh edge).
FeatureCurves feature_curves_from_edges(const SurfaceMesh& mesh, const std::vector<std::pair<int, int>>& pairs,
                                       const std::string& source, const std::function<std::string(size_t)>& where,
                                       double corner_angle = 60);

/// "none" / "" (no features), "auto", "auto:ANGLE", or a file path.
/// \throw InputError("--features", ...).
FeatureCurves feature_curves_for(const SurfaceMesh& mesh, const std::string& spec);

}  // namespace ccbn
