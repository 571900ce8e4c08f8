#pragma once
// One density's comparison in `ccbn compare`: every method run at n (and
// over the sweep), every external point set measured, and the section's
// figures and CSVs written under its prefix.
#include <functional>
#include <string>
#include <vector>

#include "compare_files.h"
#include "io/point_set_io.h"
#include "report/compare_report.h"
#include "sampling/sampling_method.h"

namespace ccbn::cli {

struct ExternalPoints {
    std::string name, path;  ///< --points NAME=FILE
    PointSet set;
};

struct CompareSettings {
    std::vector<SamplingMethod> methods;
    std::vector<ExternalPoints> external;
    int n = 0;
    std::uint64_t seed = 1;
    std::vector<int> sweep;
    std::string size = "800x600";  ///< of the pictures
};

/// The files a section writes, relative to the output folder.
std::vector<std::string> section_files(const CompareSettings& settings, const std::string& prefix);
/// Progress stages of a section (one per method run).
int section_stages(const CompareSettings& settings);

/// \throw InputError (a point count the mesh cannot hold), SolverError.
report::CompareSummary run_compare_section(const SurfaceMesh& mesh, const std::string& density, const std::string& prefix,
                                           const CompareSettings& settings, CompareFiles& files,
                                           const std::function<void(const std::string&)>& stage);

}  // namespace ccbn::cli
