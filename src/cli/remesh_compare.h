#pragma once
// `ccbn remesh --compare DIR`: the ccbn remesh beside the dual of a CVT
// sample and CGAL's isotropic remeshing at the same vertex count, each as a
// mesh file and a picture, with the table in DIR/report.md and report.json.
#include <string>

#include "remesh/surface_remeshing.h"

namespace ccbn::cli {

struct RemeshComparison {
    const SurfaceMesh& mesh;
    const FeatureCurves& features;  ///< with the boundary loops
    const RemeshRun& ccbn;
    double ccbn_seconds;
    SampleRequest request;  ///< the ccbn run's (n, seed)
    std::string mesh_path;
};

/// Runs the two others and writes the folder. \throw OutputError, InputError.
void write_remesh_comparison(const std::string& folder, const std::vector<std::string>& inputs,
                             const RemeshComparison& comparison, bool quiet);

}  // namespace ccbn::cli
