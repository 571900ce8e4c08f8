#pragma once
// The lines the command line prints about a sampling run.
#include <string>

#include "analysis/point_set_analysis.h"
#include "sampling/surface_sampling.h"

namespace ccbn::cli {

/// One line per step: elapsed time, phase, step, capacity error and |grad_x F|.
std::string progress_line(const SampleStep& step);

/// The closing line: count, method, time, capacity error, valence-6 share, output.
std::string summary_line(const SampleResult& result, const PointSetAnalysis& analysis, const std::string& output);

}  // namespace ccbn::cli
