// Nearest-neighbour search over 3D points (PCL's FLANN k-d tree behind a small interface, so PCL's
// heavy templates stay in one translation unit).
#pragma once

#include "mrc/util/large_array.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace mrc::ann {

class KdTree3 {
public:
    // Indexes the points xyz[3 * i ...] for i in `subset` (all points when empty). Results are
    // indices into xyz. The array must outlive the tree.
    explicit KdTree3(const FloatArray& xyz, const std::vector<std::uint32_t>& subset = {});
    ~KdTree3();
    KdTree3(const KdTree3&) = delete;
    KdTree3& operator=(const KdTree3&) = delete;

    // The k nearest (fewer when the tree is smaller), nearest first; squared distances in m².
    void knn(const float* query, int k, std::vector<int>& indices, std::vector<float>& squared) const;
    // All points within radius_m, unsorted.
    void radius(const float* query, float radius_m, std::vector<int>& indices, std::vector<float>& squared) const;
    std::size_t size() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace mrc::ann
