#pragma once
// What a sampling run writes: its points with every per-point column, and
// its JSON report. `ccbn sample`, `ccbn batch`, the viewer's export and the
// Python module's report all come from here.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "analysis/point_set_analysis.h"
#include "io/point_set_io.h"
#include "sampling/surface_sampling.h"

namespace ccbn {

/// A sample's per-point data, by reference.
struct SampleTable {
    const std::vector<Vec3>& points;
    const std::vector<double>& weights;
    const std::vector<double>& capacity;
    const std::vector<double>& targets;
    const std::vector<int>& face;          ///< may be empty (then no face, u, v columns)
    const std::vector<Vec3>& barycentric;  ///< of each point in its face
    const std::vector<int>& point_class;   ///< may be empty
};

SampleTable sample_table(const SampleResult& result);

/// x y z weight capacity target u v (doubles; u, v: barycentric coordinates
/// of the face's second and third vertices) then face and class (ints;
/// class only with classes). PLY readers that do not know a column skip it.
void write_sample_points(std::ostream& out, PointFileFormat format, const SampleTable& table);

/// The run's parameters, history and timings (method ccbn), the method, the
/// density's range, the features, the classes and the point set's measures.
nlohmann::json sample_report(const SampleRequest& request, const SampleResult& result, const SurfaceMesh& mesh,
                             const PointSetAnalysis& analysis, const std::string& mesh_name,
                             const std::string& density_name);

}  // namespace ccbn
