#include "util/memory_reuse.h"

#include <cstdlib>  // defines __GLIBC__ on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ccbn {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
    // Blocks up to glibc's largest mmap threshold (32 MiB on 64-bit) come from
    // the heap, and the heap is never trimmed below 4 GiB of free space.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 0x7fffffff);
#endif
}

}  // namespace ccbn
