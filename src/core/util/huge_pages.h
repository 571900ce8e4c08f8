#pragma once
// Large allocations backed by transparent huge pages. On the virtual
// machines this project is measured on, a page fault costs microseconds and
// most kernels back memory with huge pages only where a program asks
// (transparent_hugepage=madvise). glibc asks for every block it maps when
// its tunable glibc.malloc.hugetlb=1 is set, and reads tunables only at
// start-up: so the binaries start themselves once more with it set.
// Measured (2 threads): the viewer's first frame at 1M points 5.2-5.4 s ->
// 2.3-2.9 s (llvmpipe allocating its buffers); on the command line, where
// the Cholesky factors of a million-site weight phase (0.4 GB each, made
// afresh) are the largest blocks, 1M points weights alone on the bunny 25.5
// -> 23.5 s and the whole sample on the 1.2M-face bunny 91.3 -> 86.6 s
// (lfs 122.9 -> 116.3 s), the same bits; 10K and 100K unchanged. (Before
// the factors were made in two halves and kept in single precision, whole
// command-line runs were 2-4% slower with it, so only the viewer had it.)
// Called first thing in each binary's main (not by the Python module:
// Python has started by then); CCBN_NO_HUGE_PAGES=1 turns it off, and it is
// off under valgrind (whose child would otherwise run without it).
#include <optional>
#include <string>

namespace ccbn {

/// The GLIBC_TUNABLES value with huge pages asked for, given the current
/// one (null if unset); nullopt if it already says what to do about them.
std::optional<std::string> tunables_with_huge_pages(const char* current);

/// Re-executes this program (same pid, arguments and environment, plus the
/// tunable) unless it is already set or turned off; returns if it cannot.
void restart_with_huge_pages(char** argv);

}  // namespace ccbn
