#pragma once
// One mesh sampled into files, as `ccbn sample` does it once and `ccbn
// batch` does it per mesh: the options both take, and the job itself.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "analysis/point_set_analysis.h"
#include "io/point_set_io.h"
#include "io/session_file.h"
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

/// The progress lines on stderr (unless quiet), and the first Ctrl-C as a
/// stop with the best state.
SampleProgress cli_progress(bool quiet);

/// The request the options describe (the features come with the mesh).
/// \throw InputError for bad values.
SampleRequest sample_request(const SampleOptions& options);

struct SampleJob {
    std::string mesh, output, report;  ///< report may be empty
    bool graceful_stop = false;        ///< the first Ctrl-C ends the run with its best state
    /// A viewer session to run: its density, points, weights and pins (its
    /// other settings are in the options already, see apply_session).
    std::shared_ptr<const Session> session;
    std::string session_path;
};

/// `ccbn sample --session FILE`: the job and options the session describes.
/// Optimizer options given on the command line change the session's
/// parameters; the ones the session sets itself (the mesh, -n, --seed,
/// --density, --features, --classes, --class-shares, --method) are refused.
/// \throw InputError naming the option or the file.
void apply_session(const std::string& path, const CLI::App& cmd, SampleJob& job, SampleOptions& options);

struct SampleJobOutcome {
    SampleResult result;
    PointSetAnalysis analysis;
};

/// Checks the outputs, loads the mesh, samples it and writes the points (and
/// the report) together. \throw InputError, OutputError, SolverError.
SampleJobOutcome run_sample_job(const SampleJob& job, const SampleOptions& options);

}  // namespace ccbn::cli
