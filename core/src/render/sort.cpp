#include "mrc/render/sort.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <bit>

namespace mrc::render {

std::uint32_t backToFrontKey(float depth_m) {
    if (!(depth_m > 0.0f)) return 0xFFFFFFFFu;
    // Positive floats order like their bit patterns; inverting makes far (large) depths come first.
    return ~std::bit_cast<std::uint32_t>(depth_m) & 0x7FFFFFFFu;
}

// Three passes of 11 bits (measured on 1 M depth keys, 2 cores: 8 x 4 took 7.9 ms, 11 x 3 6.2 ms,
// 16 x 2 12.1 ms). Each pass: per-chunk histograms in parallel, an exclusive scan that gives every
// chunk its own output range per digit (which keeps the sort stable), a parallel scatter. The
// first pass reads the caller's keys and writes the identity order implicitly.
void RadixSorter::sort(std::span<const std::uint32_t> keys, std::vector<std::uint32_t>& order) {
    const std::size_t n = keys.size();
    order.resize(n);
    if (n < 2) {
        if (n == 1) order[0] = 0;
        return;
    }
    constexpr int kBits = 11, kBuckets = 1 << kBits;
    constexpr std::size_t kChunks = 16;
    const std::size_t chunk = (n + kChunks - 1) / kChunks;
    keys_a_.resize(n);
    keys_b_.resize(n);
    index_b_.resize(n);
    std::array<std::array<std::uint32_t, kBuckets>, kChunks> histograms;
    const std::uint32_t* keys_in = keys.data();
    const std::uint32_t* index_in = nullptr;  // identity in the first pass
    std::uint32_t* keys_out = keys_a_.data();
    std::uint32_t* index_out = order.data();
    for (int shift = 0; shift < 32; shift += kBits) {
        tbb::parallel_for(std::size_t(0), kChunks, [&](std::size_t c) {
            auto& h = histograms[c];
            h.fill(0);
            const std::size_t end = std::min(n, (c + 1) * chunk);
            for (std::size_t i = c * chunk; i < end; ++i) ++h[(keys_in[i] >> shift) & (kBuckets - 1)];
        });
        std::uint32_t offset = 0;
        for (int b = 0; b < kBuckets; ++b)
            for (auto& h : histograms) {
                const std::uint32_t count = h[b];
                h[b] = offset;
                offset += count;
            }
        tbb::parallel_for(std::size_t(0), kChunks, [&](std::size_t c) {
            auto& h = histograms[c];
            const std::size_t end = std::min(n, (c + 1) * chunk);
            for (std::size_t i = c * chunk; i < end; ++i) {
                const std::uint32_t slot = h[(keys_in[i] >> shift) & (kBuckets - 1)]++;
                keys_out[slot] = keys_in[i];
                index_out[slot] = index_in ? index_in[i] : static_cast<std::uint32_t>(i);
            }
        });
        keys_in = keys_out;
        index_in = index_out;
        keys_out = keys_out == keys_a_.data() ? keys_b_.data() : keys_a_.data();
        index_out = index_out == order.data() ? index_b_.data() : order.data();
    }
    if (index_in != order.data()) std::copy_n(index_in, n, order.data());
}

void radixSortIndices(std::span<const std::uint32_t> keys, std::vector<std::uint32_t>& order) {
    RadixSorter sorter;
    sorter.sort(keys, order);
}

}  // namespace mrc::render
