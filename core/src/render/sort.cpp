#include "mrc/render/sort.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

namespace mrc::render {

std::uint32_t backToFrontKey(float depth_m) {
    if (!(depth_m > 0.0f)) return 0xFFFFFFFFu;
    // Positive floats order like their bit patterns; inverting makes far (large) depths come first.
    return ~std::bit_cast<std::uint32_t>(depth_m) & 0x7FFFFFFFu;
}

// Three passes of 11 bits. Each pass: per-chunk histograms in parallel, an exclusive scan giving
// every chunk its own output range per digit (which keeps the sort stable), a parallel scatter.
void radixSortIndices(std::span<const std::uint32_t> keys, std::vector<std::uint32_t>& order) {
    const std::size_t n = keys.size();
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
    if (n < 2) return;
    constexpr int kBits = 11, kBuckets = 1 << kBits;
    const std::size_t chunk = std::max<std::size_t>(65536, (n + 15) / 16);
    const std::size_t chunks = (n + chunk - 1) / chunk;
    std::vector<std::uint32_t> key_a(keys.begin(), keys.end()), key_b(n), index_b(n);
    std::vector<std::uint32_t>* keys_in = &key_a;
    std::vector<std::uint32_t>* keys_out = &key_b;
    std::vector<std::uint32_t>* index_in = &order;
    std::vector<std::uint32_t>* index_out = &index_b;
    std::vector<std::array<std::uint32_t, kBuckets>> histograms(chunks);
    for (int shift = 0; shift < 32; shift += kBits) {
        const std::uint32_t* in_keys = keys_in->data();
        tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
            auto& h = histograms[c];
            h.fill(0);
            const std::size_t end = std::min(n, (c + 1) * chunk);
            for (std::size_t i = c * chunk; i < end; ++i) ++h[(in_keys[i] >> shift) & (kBuckets - 1)];
        });
        // Skip a pass whose digit is the same for every key (common for the top bits).
        bool trivial = false;
        for (int b = 0; b < kBuckets && !trivial; ++b) {
            std::size_t total = 0;
            for (const auto& h : histograms) total += h[b];
            if (total == n) trivial = true;
            if (total) break;
        }
        if (trivial) continue;
        std::uint32_t offset = 0;
        for (int b = 0; b < kBuckets; ++b)
            for (auto& h : histograms) {
                const std::uint32_t count = h[b];
                h[b] = offset;
                offset += count;
            }
        std::uint32_t* out_keys = keys_out->data();
        const std::uint32_t* in_index = index_in->data();
        std::uint32_t* out_index = index_out->data();
        tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
            auto& h = histograms[c];
            const std::size_t end = std::min(n, (c + 1) * chunk);
            for (std::size_t i = c * chunk; i < end; ++i) {
                const std::uint32_t slot = h[(in_keys[i] >> shift) & (kBuckets - 1)]++;
                out_keys[slot] = in_keys[i];
                out_index[slot] = in_index[i];
            }
        });
        std::swap(keys_in, keys_out);
        std::swap(index_in, index_out);
    }
    if (index_in != &order) order.swap(*index_in);
}

}  // namespace mrc::render
