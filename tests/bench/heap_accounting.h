// Heap accounting for benchmarks: replaces the global operator new/delete (plain and aligned) to
// track current and peak bytes. Include in exactly one translation unit of a benchmark binary.
#pragma once

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>

#include "mrc/util/large_block_pool.h"

namespace {
inline std::atomic<std::size_t> g_current{0}, g_peak{0};
void noteAlloc(std::size_t n) {
    const std::size_t now = g_current.fetch_add(n) + n;
    std::size_t peak = g_peak.load();
    while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
    }
}
// Starts a peak measurement: returns the bytes in use now. Retained large blocks go back first, so
// no allocation can reuse one unseen: the peak then counts every array, as on a first load.
std::size_t startPeakMeasurement() {
    mrc::releaseRetainedLargeBlocks();
    const std::size_t now = g_current.load();
    g_peak.store(now);
    return now;
}
}  // namespace
void* operator new(std::size_t n) {
    void* p = std::malloc(n + 16);
    if (!p) throw std::bad_alloc();
    std::memcpy(p, &n, sizeof n);
    noteAlloc(n);
    return static_cast<char*>(p) + 16;
}
void operator delete(void* p) noexcept {
    if (!p) return;
    char* base = static_cast<char*>(p) - 16;
    std::size_t n;
    std::memcpy(&n, base, sizeof n);
    g_current.fetch_sub(n);
    std::free(base);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
void* operator new(std::size_t n, std::align_val_t alignment) {
    const std::size_t a = static_cast<std::size_t>(alignment);
    void* p = std::aligned_alloc(a, (n + a + a - 1) / a * a);  // room for the size in front
    if (!p) throw std::bad_alloc();
    std::memcpy(p, &n, sizeof n);
    noteAlloc(n);
    return static_cast<char*>(p) + a;
}
void operator delete(void* p, std::align_val_t alignment) noexcept {
    if (!p) return;
    char* base = static_cast<char*>(p) - static_cast<std::size_t>(alignment);
    std::size_t n;
    std::memcpy(&n, base, sizeof n);
    g_current.fetch_sub(n);
    std::free(base);
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete[](void* p) noexcept { operator delete(p); }
void operator delete[](void* p, std::size_t) noexcept { operator delete(p); }

