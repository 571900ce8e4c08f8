#include "analysis/point_set_analysis.h"

#include <cmath>

#include "rpd/restricted_power_diagram.h"
#include "spatial/surface_projector.h"

namespace ccbn {
namespace {

/// Each point's normal and local spacing d_hex sqrt(rho_mean / rho), the frame the DDA and the PCF read in.
struct LocalFrames {
    std::vector<Vec3> normals;
    std::vector<double> spacing;
};

LocalFrames local_frames(const SurfaceMesh& mesh, const std::vector<Vec3>& points) {
    const double area = surface_area(mesh), rho_mean = density_integral(mesh) / area;
    const double spacing = hexagonal_spacing(area, static_cast<int>(points.size()));
    SurfaceProjector projector(mesh);
    LocalFrames frames;
    for (const SurfacePoint& p : projector.closest_all(points)) {
        frames.normals.push_back(triangle_normal(mesh, p.triangle));
        frames.spacing.push_back(spacing * std::sqrt(rho_mean / density_at(mesh, p.triangle, p.position)));
    }
    return frames;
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
    const LocalFrames frames = local_frames(mesh, points);
    a.spacing = spacing_statistics(points, frames.spacing, surface_area(mesh));
    a.pair_correlation = pair_correlation(points, frames.spacing);
    if (options.spectrum) {
        a.spectrum = dda_spectrum(points, frames.normals, frames.spacing, options.spectrum_params);
        a.radial = radial_power_measures(a.spectrum);
    }
    return a;
}

}  // namespace ccbn
