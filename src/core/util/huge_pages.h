#pragma once
// Large allocations backed by transparent huge pages. On the virtual
// machines this project is measured on, a page fault costs microseconds and
// most kernels back memory with huge pages only where a program asks
// (transparent_hugepage=madvise). glibc asks for every block it maps when
// its tunable glibc.malloc.hugetlb=1 is set, and reads tunables only at
// start-up: so the viewer starts itself once more with it set. Measured
// (bunny, 1M points, 2 threads): the viewer's first frame 5.2-5.4 s -> 2.3-2.9
// s (llvmpipe allocating its buffers), its start 13.7 -> 7.5-10.2 s. The
// command line does not: one diagram on the 1.2M-face bunny was 4% faster
// with it, but whole runs, whose memory is reused from diagram to diagram
// (memory_reuse.h), were 2-4% slower (1M points on that mesh: 167.9 s
// against 160.8 s of optimizer time, the same bits).
// Called first thing in the viewer's main; CCBN_NO_HUGE_PAGES=1 turns it off, and it is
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
