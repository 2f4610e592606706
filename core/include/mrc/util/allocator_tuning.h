// Process-wide allocator settings for programs that work on many large images (mrcompare, the
// benchmarks). glibc serves blocks over its mmap threshold (at most 32 MiB) straight from the
// kernel and returns them on free, so every image-sized temporary (a 2064 × 2208 double plane is
// 36 MiB) is page-faulted in afresh: measured, that was a third of SSIM's and a fifth of FLIP's
// time on a Quest 3 sized pair. Keeping such blocks in the heap makes SSIM + MS-SSIM 3× faster.
// Call once at the start of main(); a library must not change its host's allocator.
#pragma once

namespace mrc {

void keepLargeAllocationsInTheHeap();

}  // namespace mrc
