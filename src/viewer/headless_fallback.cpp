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

int run_headless_fallback(const std::string& mesh_path, const std::string& reason) {
    const std::string snapshot = "ccbn-snapshot.png", points = "ccbn-points.ply";
    std::cerr << "ccbn-viewer: no display (" << reason << "); sampling 2000 points headless and writing "
              << points << " and " << snapshot << " instead\n";
    int code = run_cli({"sample", mesh_path, "-n", "2000", "-o", points, "--quiet"});
    if (code != 0 && code != 2) return code;  // 2: written, short of the tolerance
    return run_cli({"snapshot", mesh_path, "--points", points, "--color", "cells", "-o", snapshot});
}

}  // namespace ccbn::viewer
