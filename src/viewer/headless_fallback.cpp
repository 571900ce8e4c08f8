#include "headless_fallback.h"

#include <filesystem>
#include <iostream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace ccbn::viewer {

int run_headless_fallback(const std::string& mesh_path, const std::string& reason) {
    const std::string snapshot = "ccbn-snapshot.png", points = "ccbn-points.ply";
    std::cerr << "ccbn-viewer: no display (" << reason << "); writing a headless snapshot " << snapshot
              << " and a point set " << points << " instead\n";
    std::filesystem::path cli = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "ccbn";
    std::vector<std::string> args = {cli.string(), "snapshot", mesh_path, "--random", "2000",
                                     "--points-out", points, "-o", snapshot};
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

}  // namespace ccbn::viewer
