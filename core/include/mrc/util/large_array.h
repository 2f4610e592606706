// Arrays for per-point and per-splat data. Large ones are allocated on 2 MiB boundaries and
// marked for transparent huge pages: filling a fresh 250 MB array then takes about 500 page faults
// instead of 60 000. On the machines we measured (virtual machines, where a page fault costs
// several microseconds) that cut zero-filling 248 MB from about 450 ms to about 20 ms.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#include <sys/mman.h>

namespace mrc {

template <typename T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;
    static constexpr std::size_t kThresholdBytes = std::size_t(4) << 20;

    HugePageAllocator() noexcept = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kThresholdBytes) return static_cast<T*>(::operator new(bytes));
        const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
        void* p = ::operator new(rounded, std::align_val_t{kHugePageBytes});
        ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) noexcept {
        if (n * sizeof(T) < kThresholdBytes) ::operator delete(p);
        else ::operator delete(p, std::align_val_t{kHugePageBytes});
    }
    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }
};

template <typename T>
using LargeArray = std::vector<T, HugePageAllocator<T>>;
using FloatArray = LargeArray<float>;

}  // namespace mrc
