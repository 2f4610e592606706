// Integer voxel coordinates packed into 64-bit keys, and an open-addressing table from keys to
// dense slot numbers: the shared core of the density filter, voxel downsampling and the voxelised
// target of VGICP. O(N), no per-entry allocation.
#pragma once

#include "mrc/util/large_array.h"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace mrc {

// 21 bits per axis (±1 048 576 voxels: ±10 km at 1 cm).
inline std::uint64_t voxelKey(const Eigen::Vector3i& v) {
    constexpr std::int64_t kOffset = 1 << 20;
    return (static_cast<std::uint64_t>(v.x() + kOffset) & 0x1fffff) | ((static_cast<std::uint64_t>(v.y() + kOffset) & 0x1fffff) << 21) |
           ((static_cast<std::uint64_t>(v.z() + kOffset) & 0x1fffff) << 42);
}
// The key's three 21-bit coordinates interleaved (x lowest): sorting by it puts voxels near in
// space mostly near in order (a Z-order curve).
inline std::uint64_t mortonOfVoxelKey(std::uint64_t key) {
    auto spread = [](std::uint64_t v) {  // bit i of v to bit 3i
        v &= 0x1fffff;
        v = (v | v << 32) & 0x1f00000000ffffull;
        v = (v | v << 16) & 0x1f0000ff0000ffull;
        v = (v | v << 8) & 0x100f00f00f00f00full;
        v = (v | v << 4) & 0x10c30c30c30c30c3ull;
        v = (v | v << 2) & 0x1249249249249249ull;
        return v;
    };
    return spread(key) | spread(key >> 21) << 1 | spread(key >> 42) << 2;
}
inline Eigen::Vector3i voxelOf(const Eigen::Vector3f& p, float inverse_size) {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() * inverse_size)), static_cast<int>(std::floor(p.y() * inverse_size)),
                           static_cast<int>(std::floor(p.z() * inverse_size)));
}

// Maps keys to slots 0, 1, 2, ... in order of first insertion.
class VoxelTable {
public:
    explicit VoxelTable(std::size_t expected_keys = 1024) {
        std::size_t capacity = 16;
        while (capacity < 2 * expected_keys) capacity <<= 1;
        keys_.assign(capacity, kEmpty);
        slots_.resize(capacity);
        mask_ = capacity - 1;
    }
    // The key's slot, inserting it when new.
    std::uint32_t insert(std::uint64_t key) {
        if (2 * (size_ + 1) > keys_.size()) grow();
        std::size_t i = hash(key) & mask_;
        while (true) {
            if (keys_[i] == key) return slots_[i];
            if (keys_[i] == kEmpty) {
                keys_[i] = key;
                slots_[i] = static_cast<std::uint32_t>(size_);
                return static_cast<std::uint32_t>(size_++);
            }
            i = (i + 1) & mask_;
        }
    }
    // The key's slot, or -1.
    std::int64_t find(std::uint64_t key) const {
        std::size_t i = hash(key) & mask_;
        while (true) {
            if (keys_[i] == key) return slots_[i];
            if (keys_[i] == kEmpty) return -1;
            i = (i + 1) & mask_;
        }
    }
    std::size_t size() const { return size_; }

private:
    static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
    static std::size_t hash(std::uint64_t key) {
        key ^= key >> 33;
        key *= 0xff51afd7ed558ccdull;
        key ^= key >> 33;
        return static_cast<std::size_t>(key);
    }
    void grow() {
        LargeArray<std::uint64_t> keys(keys_.size() * 2, kEmpty);
        LargeArray<std::uint32_t> slots(keys.size());
        const std::size_t mask = keys.size() - 1;
        for (std::size_t i = 0; i < keys_.size(); ++i) {
            if (keys_[i] == kEmpty) continue;
            std::size_t j = hash(keys_[i]) & mask;
            while (keys[j] != kEmpty) j = (j + 1) & mask;
            keys[j] = keys_[i];
            slots[j] = slots_[i];
        }
        keys_.swap(keys);
        slots_.swap(slots);
        mask_ = mask;
    }
    LargeArray<std::uint64_t> keys_;
    LargeArray<std::uint32_t> slots_;
    std::size_t mask_ = 0;
    std::size_t size_ = 0;
};

}  // namespace mrc
