#pragma once
// `ccbn remesh`: a sample's restricted regular triangulation as a mesh,
// made manifold where the cells do not give one (remesh_repair.h), with the
// measures of how good it is (remesh_measures.h).
#include <memory>
#include <vector>

#include "features/feature_curves.h"
#include "remesh/remesh_measures.h"
#include "remesh/remesh_repair.h"
#include "sampling/surface_sampling.h"

namespace ccbn {

struct Remesh {
    std::vector<Vec3> positions;  ///< vertex i is point i
    std::vector<Triangle> triangles;
    int outvoted = 0;           ///< meeting points seen from one cell only (dropped)
    int split_orientation = 0;  ///< triangles whose meeting points disagreed on the turn
    int cells_in_pieces = 0;    ///< cells with more than one connected component
    int off_main = 0;           ///< triangles met on a cell's other component (dropped)
    RemeshRepairs repairs;
    RemeshMeasures measures;
};

/// The features a remesh samples with: `curves` and the mesh's boundary
/// loops, so that points sit on the boundary and the remesh keeps it.
FeatureCurves remesh_features(const SurfaceMesh& mesh, const FeatureCurves& curves);

/// `targets`: the points' target capacities (empty: equal); `features`:
/// the curves whose edges the measures check (remesh_features).
/// \pre points and weights finite, of one size >= 1; the mesh validated.
Remesh remesh_from_points(const SurfaceMesh& mesh, const std::vector<Vec3>& points, const std::vector<double>& weights,
                          const std::vector<double>& targets, const FeatureCurves& features = {});

/// The randomness step's sigma a remesh samples with unless told otherwise:
/// the paper's 0.3 leaves about 2% of the angles under 30 degrees (n =
/// 5000 on a sphere), 0.2 a third of a percent, with the blue noise kept.
constexpr double kRemeshNoise = 0.2;

/// Where a remesh sampled again with a higher density, and why.
struct DensityRaise {
    int round;       ///< 1 for the first resampling
    Vec3 where;      ///< a repair of the round before
    double radius;   ///< mesh vertices this close had their density multiplied
    double factor;
};

struct RemeshRun {
    SampleResult sample;   ///< the last round's
    Remesh remesh;
    SurfaceMesh mesh;      ///< the input with the density the last round sampled
    std::vector<DensityRaise> raised;
};

/// Samples the mesh with the request (its features and the boundary loops)
/// and remeshes the sample. Where a part is too thin for the points (the
/// topology is not the input's, or it took serious repairs), the density is
/// doubled around the repairs and the mesh sampled again, up to
/// `max_rounds` more times; the best round is kept (topology, then fewer
/// repairs), and its density is the one the cells hold their shares of.
/// A round whose sampling stops short (progress said stop) is the last.
/// \throw what sample_surface throws.
RemeshRun remesh_surface(const SurfaceMesh& mesh, SampleRequest request, const SampleProgress& progress = {},
                         int max_rounds = 3);

}  // namespace ccbn
