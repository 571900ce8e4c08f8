#include "util/huge_pages.h"

#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace ccbn {

namespace {
constexpr const char* kTunable = "glibc.malloc.hugetlb";
}

std::optional<std::string> tunables_with_huge_pages(const char* current) {
    const std::string tunables = current ? current : "";
    if (tunables.find(kTunable) != std::string::npos) return std::nullopt;  // the user's choice stands
    return (tunables.empty() ? "" : tunables + ":") + kTunable + "=1";
}

void restart_with_huge_pages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
    const char* off = std::getenv("CCBN_NO_HUGE_PAGES");
    if (off && std::strcmp(off, "0") != 0) return;
    const char* preload = std::getenv("LD_PRELOAD");
    if (preload && std::strstr(preload, "vgpreload")) return;  // valgrind
    const std::optional<std::string> tunables = tunables_with_huge_pages(std::getenv("GLIBC_TUNABLES"));
    if (!tunables || setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    // Not restarted (no /proc, say): go on as started, the tunable left for
    // the child processes, which is harmless.
#else
    (void)argv;
#endif
}

}  // namespace ccbn
