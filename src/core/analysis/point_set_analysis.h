#pragma once
// Every measure of a point set on a mesh in one place (`ccbn analyze`, the
// reports of `ccbn sample` and `ccbn compare`): capacity error of the power
// cells, valences, spacing and the DDA spectrum.
#include <vector>

#include "analysis/capacity_statistics.h"
#include "analysis/dda_spectrum.h"
#include "analysis/pair_correlation.h"
#include "analysis/radial_power_measures.h"
#include "analysis/spacing_statistics.h"
#include "analysis/valence_histogram.h"
#include "mesh/surface_mesh.h"
#include "rpd/restricted_power_diagram.h"

namespace ccbn {

struct AnalysisOptions {
    bool spectrum = true;
    SpectrumParams spectrum_params;
};

struct PointSetAnalysis {
    int points = 0;
    CapacityStatistics capacity;
    ValenceHistogram valence;
    SpacingStatistics spacing;
    PairCorrelation pair_correlation;  ///< in local spacings
    Spectrum spectrum;  ///< empty unless options.spectrum
    RadialPowerMeasures radial;  ///< with the spectrum
};

/// targets: per-point target capacities, or empty for the uniform M / n.
PointSetAnalysis analyze_point_set(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                   const std::vector<double>& weights, const std::vector<double>& targets,
                                   const AnalysisOptions& options = {});
/// The same from the points' diagram, when the caller has computed it already.
PointSetAnalysis analyze_point_set(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                   const RestrictedPowerDiagram& diagram, const std::vector<double>& targets,
                                   const AnalysisOptions& options = {});

}  // namespace ccbn
