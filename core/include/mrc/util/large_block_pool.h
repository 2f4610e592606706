// Memory for large arrays (LargeArray's blocks of 4 MiB and more): 2 MiB-aligned, advised for
// transparent huge pages, and kept for a while after being freed.
//
// Why keep them: every fresh page must be zeroed by the kernel before we may write it, and on the
// machines we measured that zeroing is half the cost of parsing a 248 MB PLY (11 GB/s on one core,
// about what the parse itself moves). Loading a file again, a filter run again on a cloud of the
// same size, or a benchmark's next iteration then writes into blocks it already owns.
//
// What keeps this from costing memory:
//  - a freed block is reused only by an allocation of exactly its size (rounded to 2 MiB);
//  - the first allocation that cannot reuse one returns every retained block to the system before
//    it allocates, so among large arrays retained blocks never add to a peak. Until then they do
//    sit beside ordinary allocations (std::vector and the like, which the pool cannot see): the
//    registration benchmark's peak heap grows from 0.36 to 0.47 times its input clouds for it;
//  - the retained total is capped (largeBlockRetentionLimitBytes, default the smaller of 1 GiB and
//    1/16 of physical memory; the environment variable MRC_RETAINED_BLOCKS_MB sets it, 0 turns
//    retention off), and releaseRetainedLargeBlocks() hands them all back at once;
//  - retained blocks are marked MADV_FREE, so under memory pressure the kernel may take their
//    pages back without swapping (they then read as zero pages and are faulted in anew).
// Under AddressSanitizer retention is off, so a use after free of a large array is still caught.
#pragma once

#include <cstddef>

namespace mrc {

inline constexpr std::size_t kLargeBlockAlignmentBytes = std::size_t(2) << 20;

// A block of at least `bytes`, aligned to 2 MiB; throws std::bad_alloc.
void* allocateLargeBlock(std::size_t bytes);
// Frees (or retains) a block from allocateLargeBlock; `bytes` as passed to it.
void freeLargeBlock(void* block, std::size_t bytes) noexcept;

// Hands every retained block back to the system.
void releaseRetainedLargeBlocks() noexcept;
// The cap on retained bytes; 0 turns retention off (and releases what is retained).
void setLargeBlockRetentionLimitBytes(std::size_t bytes) noexcept;
std::size_t largeBlockRetentionLimitBytes() noexcept;
std::size_t retainedLargeBlockBytes() noexcept;

// Sets the cap while it lives and restores the previous one after (both steps empty the pool): for
// a measurement of first loads (0) or a test of the pool itself.
class LargeBlockRetentionScope {
public:
    explicit LargeBlockRetentionScope(std::size_t limit_bytes) noexcept : previous_(largeBlockRetentionLimitBytes()) {
        setLargeBlockRetentionLimitBytes(limit_bytes);
    }
    ~LargeBlockRetentionScope() { setLargeBlockRetentionLimitBytes(previous_); }
    LargeBlockRetentionScope(const LargeBlockRetentionScope&) = delete;
    LargeBlockRetentionScope& operator=(const LargeBlockRetentionScope&) = delete;

private:
    std::size_t previous_;
};

}  // namespace mrc
