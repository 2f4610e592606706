#include "mrc/util/large_block_pool.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <mutex>
#include <new>
#include <vector>

#include <sys/mman.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define MRC_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MRC_ADDRESS_SANITIZER 1
#endif
#endif

namespace mrc {

namespace {

std::size_t roundedSize(std::size_t bytes) {
    return (bytes + kLargeBlockAlignmentBytes - 1) / kLargeBlockAlignmentBytes * kLargeBlockAlignmentBytes;
}

std::size_t defaultLimitBytes() {
#ifdef MRC_ADDRESS_SANITIZER
    return 0;
#else
    if (const char* text = std::getenv("MRC_RETAINED_BLOCKS_MB")) {
        std::size_t megabytes = 0;
        const char* end = text + std::strlen(text);
        const auto [stop, error] = std::from_chars(text, end, megabytes);
        if (error == std::errc() && stop == end && megabytes <= (std::size_t(1) << 40)) return megabytes << 20;
        std::fprintf(stderr, "warning: MRC_RETAINED_BLOCKS_MB='%s' is not a whole number of MiB; ignored\n", text);
    }
    const long pages = ::sysconf(_SC_PHYS_PAGES), page_bytes = ::sysconf(_SC_PAGESIZE);
    const std::size_t physical = pages > 0 && page_bytes > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page_bytes) : 0;
    return std::min(std::size_t(1) << 30, physical / 16);
#endif
}

// A cloud has a handful of large arrays; a few clouds' worth is plenty.
constexpr std::size_t kMaxRetainedBlocks = 64;

struct Block {
    void* address;
    std::size_t bytes;  // rounded
};

struct Pool {
    Pool() { retained.reserve(kMaxRetainedBlocks); }
    std::mutex mutex;
    std::vector<Block> retained;  // oldest first; never grows past its reserve
    std::size_t retained_bytes = 0;
    std::size_t limit_bytes = defaultLimitBytes();
};

// Never destroyed: arrays owned by other static objects may be freed after it would be.
Pool& pool() {
    static Pool* const instance = new Pool;
    return *instance;
}

void systemFree(const Block& block) noexcept { ::operator delete(block.address, std::align_val_t{kLargeBlockAlignmentBytes}); }

// Under the pool's lock; frees without allocating, so it may run in noexcept paths.
void releaseAll(Pool& p) noexcept {
    for (const Block& block : p.retained) systemFree(block);
    p.retained.clear();
    p.retained_bytes = 0;
}

}  // namespace

void* allocateLargeBlock(std::size_t bytes) {
    const std::size_t rounded = roundedSize(bytes);
    if (rounded < bytes) throw std::bad_array_new_length();
    Pool& p = pool();
    {
        const std::lock_guard lock(p.mutex);
        // The newest first: its pages are the likeliest to still be in cache.
        for (auto it = p.retained.rbegin(); it != p.retained.rend(); ++it)
            if (it->bytes == rounded) {
                void* address = it->address;
                p.retained.erase(std::next(it).base());
                p.retained_bytes -= rounded;
                return address;
            }
        releaseAll(p);  // nothing fits: none of them may add to this allocation's peak
    }
    void* address = ::operator new(rounded, std::align_val_t{kLargeBlockAlignmentBytes});
    ::madvise(address, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
    return address;
}

void freeLargeBlock(void* block, std::size_t bytes) noexcept {
    if (!block) return;
    const Block freed{block, roundedSize(bytes)};
    Pool& p = pool();
    const std::lock_guard lock(p.mutex);
    if (freed.bytes > p.limit_bytes || p.retained.size() == p.retained.capacity()) {
        systemFree(freed);  // the second test: growing the list could throw here
        return;
    }
    std::size_t drop = 0;  // the oldest go first
    while (p.retained_bytes + freed.bytes > p.limit_bytes) {
        systemFree(p.retained[drop]);
        p.retained_bytes -= p.retained[drop].bytes;
        ++drop;
    }
    p.retained.erase(p.retained.begin(), p.retained.begin() + static_cast<std::ptrdiff_t>(drop));
    ::madvise(freed.address, freed.bytes, MADV_FREE);  // the kernel may reclaim it meanwhile
    p.retained.push_back(freed);
    p.retained_bytes += freed.bytes;
}

void releaseRetainedLargeBlocks() noexcept {
    Pool& p = pool();
    const std::lock_guard lock(p.mutex);
    releaseAll(p);
}

void setLargeBlockRetentionLimitBytes(std::size_t bytes) noexcept {
    Pool& p = pool();
    const std::lock_guard lock(p.mutex);
    p.limit_bytes = bytes;
    releaseAll(p);
}

std::size_t largeBlockRetentionLimitBytes() noexcept {
    Pool& p = pool();
    const std::lock_guard lock(p.mutex);
    return p.limit_bytes;
}

std::size_t retainedLargeBlockBytes() noexcept {
    Pool& p = pool();
    const std::lock_guard lock(p.mutex);
    return p.retained_bytes;
}

}  // namespace mrc
