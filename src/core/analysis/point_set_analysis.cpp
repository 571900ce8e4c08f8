#include "analysis/point_set_analysis.h"

#include <cmath>

#include "rpd/restricted_power_diagram.h"
#include "spatial/surface_projector.h"

namespace ccbn {
namespace {

Spectrum surface_spectrum(const SurfaceMesh& mesh, const std::vector<Vec3>& points, const SpectrumParams& params) {
    const double area = surface_area(mesh), rho_mean = density_integral(mesh) / area;
    const double spacing = hexagonal_spacing(area, static_cast<int>(points.size()));
    SurfaceProjector projector(mesh);
    std::vector<Vec3> normals;
    std::vector<double> local_spacing;
    for (const SurfacePoint& p : projector.closest_all(points)) {
        normals.push_back(triangle_normal(mesh, p.triangle));
        local_spacing.push_back(spacing * std::sqrt(rho_mean / density_at(mesh, p.triangle, p.position)));
    }
    return dda_spectrum(points, normals, local_spacing, params);
}

}  // namespace

PointSetAnalysis analyze_point_set(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                   const std::vector<double>& weights, const std::vector<double>& targets,
                                   const AnalysisOptions& options) {
    return analyze_point_set(mesh, points, compute_restricted_power_diagram(mesh, points, weights), targets, options);
}

PointSetAnalysis analyze_point_set(const SurfaceMesh& mesh, const std::vector<Vec3>& points,
                                   const RestrictedPowerDiagram& rpd, const std::vector<double>& targets,
                                   const AnalysisOptions& options) {
    PointSetAnalysis a;
    a.points = static_cast<int>(points.size());
    a.capacity = targets.empty() ? capacity_statistics(rpd.capacity, density_integral(mesh))
                                 : capacity_statistics(rpd.capacity, targets);
    a.valence = valence_histogram(rpd.valence);
    a.spacing = spacing_statistics(points, surface_area(mesh));
    if (options.spectrum) a.spectrum = surface_spectrum(mesh, points, options.spectrum_params);
    return a;
}

}  // namespace ccbn
