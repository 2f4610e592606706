// Arrays for per-point and per-splat data. Large ones are allocated on 2 MiB boundaries and
// marked for transparent huge pages: filling a fresh 250 MB array then takes about 500 page faults
// instead of 60 000. On the machines we measured (virtual machines, where a page fault costs
// several microseconds) that cut zero-filling 248 MB from about 450 ms to about 20 ms. Their
// blocks come from large_block_pool.h, which also keeps freed ones for an array of the same size.
#pragma once

#include "mrc/util/large_block_pool.h"

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace mrc {

namespace detail {
inline thread_local bool skip_zero_fill = false;
}

// While one is alive on this thread, growing a LargeArray of a trivial type (resize(n), a
// constructor with a count) leaves the new elements uninitialised. For readers that overwrite
// every element: zero-filling first would touch each fresh page on one thread, and the page
// faults then dominate a large load (they cost more than the parse itself for a 248 MB PLY).
class SkipZeroFillScope {
public:
    SkipZeroFillScope() noexcept : previous_(detail::skip_zero_fill) { detail::skip_zero_fill = true; }
    ~SkipZeroFillScope() { detail::skip_zero_fill = previous_; }
    SkipZeroFillScope(const SkipZeroFillScope&) = delete;
    SkipZeroFillScope& operator=(const SkipZeroFillScope&) = delete;

private:
    bool previous_;
};

template <typename T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t kThresholdBytes = std::size_t(4) << 20;

    HugePageAllocator() noexcept = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kThresholdBytes) return static_cast<T*>(::operator new(bytes));
        return static_cast<T*>(allocateLargeBlock(bytes));
    }
    void deallocate(T* p, std::size_t n) noexcept {
        if (n * sizeof(T) < kThresholdBytes) ::operator delete(p);
        else freeLargeBlock(p, n * sizeof(T));
    }
    template <typename U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        if constexpr (std::is_trivially_default_constructible_v<U>) {
            if (detail::skip_zero_fill) {
                ::new (static_cast<void*>(p)) U;  // default-initialised: left as the page was
                return;
            }
        }
        ::new (static_cast<void*>(p)) U();
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }
};

template <typename T>
using LargeArray = std::vector<T, HugePageAllocator<T>>;
using FloatArray = LargeArray<float>;

// n elements left uninitialised (for trivial T), for code that writes every one of them.
template <typename T>
LargeArray<T> uninitialisedArray(std::size_t n) {
    const SkipZeroFillScope every_element_is_written_by_the_caller;
    return LargeArray<T>(n);
}

}  // namespace mrc
