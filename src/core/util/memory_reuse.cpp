#include "util/memory_reuse.h"

#include <cstdlib>  // defines __GLIBC__ on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ccbn {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
    // All blocks come from the heap, and the heap is never trimmed below
    // 2 GiB of free space. Raising the mmap threshold to its largest (32 MiB
    // on 64-bit) was not enough: a million-site diagram's arrays are larger,
    // and were mapped and faulted in afresh each time (bench rpd, 1M sites on
    // the bunny: the reduction took 530-730 ms with mmap, 180-195 ms without).
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 0x7fffffff);
#endif
}

}  // namespace ccbn
