#include "mrc/util/allocator_tuning.h"

#include <malloc.h>

namespace mrc {

void keepLargeAllocationsInTheHeap() {
#if defined(__GLIBC__)
    // Blocks up to 1 GiB come from the heap, and freed memory stays with the process up to 1 GiB.
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace mrc
