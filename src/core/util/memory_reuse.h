#pragma once
// Keeps the memory a process frees for its own reuse instead of returning it
// to the system. Each restricted power diagram allocates tens of megabytes
// of per-triangle records and frees them again; by default glibc hands large
// blocks back (munmap, heap trimming) and the next diagram faults every page
// in afresh. On the virtual machines this project is measured on a page
// fault costs microseconds: at 100K sites the faults took a third of an RPD
// (bunny, 2 threads: 510 ms with the default policy, 325 ms with reuse).
// Called at the start of the binaries' main and when the Python module is
// imported; the library itself never changes it.

namespace ccbn {

/// Whether blocks larger than glibc's largest mmap threshold (32 MiB) are
/// mapped on their own (and unmapped when freed) or come from the heap too.
enum class LargeBlocks { Mapped, FromHeap };

void keep_freed_memory_for_reuse(LargeBlocks large = LargeBlocks::FromHeap);

}  // namespace ccbn
