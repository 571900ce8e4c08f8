#include "util/memory_reuse.h"

#include <cstdlib>  // defines __GLIBC__ on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ccbn {

void keep_freed_memory_for_reuse(LargeBlocks large) {
#if defined(__GLIBC__)
    // Blocks up to glibc's largest mmap threshold (32 MiB on 64-bit) come
    // from the heap, and the heap is never trimmed below 2 GiB of free space.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 0x7fffffff);
    // Larger blocks too, unless asked otherwise: a million-site diagram's
    // arrays are larger, and were mapped and faulted in afresh each time
    // (bench rpd, 1M sites on the bunny: the reduction took 530-730 ms with
    // mmap, 180-195 ms without). The viewer keeps them mapped: its snapshots
    // of a million cells are freed on another thread while the render loop
    // allocates, and from the heap its longest frames and its peak grew.
    if (large == LargeBlocks::FromHeap) mallopt(M_MMAP_MAX, 0);
#endif
}

}  // namespace ccbn
