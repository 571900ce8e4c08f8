#pragma once
// One mesh sampled into files, as `ccbn sample` does it once and `ccbn
// batch` does it per mesh: the options both take, and the job itself.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "analysis/point_set_analysis.h"
#include "io/point_set_io.h"
#include "optimizer_options.h"
#include "sampling/surface_sampling.h"

namespace ccbn::cli {

/// The sampling options of sample and batch (not the mesh and the outputs).
struct SampleOptions {
    std::string density, classes, class_shares, method = "ccbn", features = "none";
    int n = 0;
    unsigned long seed = 1;
    bool ascii = false, quiet = false;
    OptimizerOptions optimizer;
};

void add_sample_options(CLI::App* cmd, SampleOptions& options);

/// The request the options describe (the features come with the mesh).
/// \throw InputError for bad values.
SampleRequest sample_request(const SampleOptions& options);

struct SampleJob {
    std::string mesh, output, report;  ///< report may be empty
    bool graceful_stop = false;        ///< the first Ctrl-C ends the run with its best state
};

struct SampleJobOutcome {
    SampleResult result;
    PointSetAnalysis analysis;
};

/// Checks the outputs, loads the mesh, samples it and writes the points (and
/// the report) together. \throw InputError, OutputError, SolverError.
SampleJobOutcome run_sample_job(const SampleJob& job, const SampleOptions& options);

}  // namespace ccbn::cli
