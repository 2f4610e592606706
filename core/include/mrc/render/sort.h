// Depth ordering of splats: a multi-threaded, stable LSD radix sort of 32-bit keys.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace mrc::render {

// `order` becomes the indices of `keys` in ascending key order, equal keys in index order.
void radixSortIndices(std::span<const std::uint32_t> keys, std::vector<std::uint32_t>& order);

// Key of an eye-space depth (m, positive in front) such that ascending keys run back to front:
// far splats first, as back-to-front blending needs. Depths <= 0 sort last.
std::uint32_t backToFrontKey(float depth_m);

}  // namespace mrc::render
