// In-place removal of per-item records from parallel arrays (points, splats) by a keep mask.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mrc {

// Keeps record i (of `width` values) where keep[i] != 0, in order; an empty array stays empty.
template <typename Array>
void compactRecords(Array& array, std::size_t width, std::span<const std::uint8_t> keep) {
    if (array.empty()) return;
    std::size_t out = 0;
    for (std::size_t i = 0; i < keep.size(); ++i) {
        if (!keep[i]) continue;
        if (out != i)
            for (std::size_t k = 0; k < width; ++k) array[out * width + k] = array[i * width + k];
        ++out;
    }
    array.resize(out * width);
}

}  // namespace mrc
