// Depth ordering of splats: a multi-threaded, stable LSD radix sort of 32-bit keys.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace mrc::render {

// Keeps its scratch buffers between calls, so that sorting every frame allocates nothing.
class RadixSorter {
public:
    // `order` becomes the indices of `keys` in ascending key order, equal keys in index order.
    void sort(std::span<const std::uint32_t> keys, std::vector<std::uint32_t>& order);

private:
    std::vector<std::uint32_t> keys_a_, keys_b_, index_b_;
};

// The same with fresh scratch buffers, for one-off sorts.
void radixSortIndices(std::span<const std::uint32_t> keys, std::vector<std::uint32_t>& order);

// Key of an eye-space depth (m, positive in front) such that ascending keys run back to front:
// far splats first, as back-to-front blending needs. Depths <= 0 sort last.
std::uint32_t backToFrontKey(float depth_m);

}  // namespace mrc::render
