#include "headless_fallback.h"

#include <filesystem>
#include <iostream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace ccbn::viewer {
namespace {

/// Runs the command line tool next to this binary and returns its exit code.
int run_cli(std::vector<std::string> args) {
    std::filesystem::path cli = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "ccbn";
    args.insert(args.begin(), cli.string());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t child = fork();
    if (child == 0) {
        execv(argv[0], argv.data());
        std::cerr << "ccbn-viewer: cannot run " << argv[0] << '\n';
        _exit(127);
    }
    int status = 0;
    if (child < 0 || waitpid(child, &status, 0) < 0) return 1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int run_headless_fallback(const HeadlessRequest& r, const std::string& reason) {
    std::cerr << "ccbn-viewer: no display (" << reason << "); sampling " << r.n << " points headless and writing "
              << r.points << " and " << r.snapshot << " instead\n";
    const int sampled = run_cli({"sample", r.mesh, "-n", std::to_string(r.n), "--seed", std::to_string(r.seed),
                                 "--features", r.features, "-o", r.points, "--quiet"});
    if (sampled != 0 && sampled != 2) return sampled;  // 2: written, short of the tolerance
    const int drawn =
        run_cli({"snapshot", r.mesh, "--points", r.points, "--color", "cells", "--size", r.size, "-o", r.snapshot});
    return drawn != 0 ? drawn : sampled;
}

}  // namespace ccbn::viewer
