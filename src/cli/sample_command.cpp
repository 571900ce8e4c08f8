#include "sample_command.h"

#include <iostream>

#include "cli_common.h"
#include "run_messages.h"
#include "sample_job.h"
#include "util/errors.h"

namespace ccbn::cli {
namespace {

struct SampleArguments {
    SampleJob job;
    SampleOptions options;
    std::string session;
    int threads = 0;
};

int run_sample(const SampleArguments& args) {
    auto threads = limit_threads(args.threads);
    const SampleJobOutcome outcome = run_sample_job(args.job, args.options);
    if (!args.options.quiet) std::cerr << summary_line(outcome.result, outcome.analysis, args.job.output) << '\n';
    if (!outcome.result.converged) {
        std::cerr << "ccbn: warning: " << outcome.result.message << '\n';
        return 2;
    }
    if (!outcome.result.message.empty()) std::cerr << "ccbn: note: " << outcome.result.message << '\n';
    return 0;
}

}  // namespace

void add_sample_command(CLI::App& app) {
    auto args = std::make_shared<SampleArguments>();
    args->job.graceful_stop = true;
    CLI::App* cmd = app.add_subcommand("sample", "Capacity-constrained blue-noise points on a mesh (Algorithm 1)");
    cmd->add_option("mesh", args->job.mesh, "Mesh file (or --session)");
    cmd->add_option("--session", args->session,
                    "Run a viewer session: its mesh, density, n, seed, features, classes, parameters, points, weights and "
                    "pins (optimizer options given here change its parameters)");
    cmd->add_option("-o,--output", args->job.output, "Point file: .ply (binary; --ascii), .xyz or .csv")->required();
    cmd->add_option("--report", args->job.report, "Write a JSON report (parameters, history, timings)");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    add_sample_options(cmd, args->options);
    cmd->callback([args, cmd] {
        if (!args->session.empty()) apply_session(args->session, *cmd, args->job, args->options);
        else if (args->job.mesh.empty()) throw InputError("mesh", "give a mesh file (or --session FILE)");
        int code = run_sample(*args);
        if (code != 0) throw CLI::RuntimeError(code);
    });
}

}  // namespace ccbn::cli
