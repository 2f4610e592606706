// Fixed-radius neighbour search on a voxel grid whose cells are as large as the radius: a query
// looks at 27 cells. For the radius searches of normals and FPFH on voxel-downsampled clouds this
// is several times faster than a k-d tree, and it is built in O(N).
#pragma once

#include "mrc/util/large_array.h"
#include "mrc/util/voxel_grid.h"

#include <cstdint>
#include <vector>

namespace mrc::ann {

class RadiusGrid {
public:
    RadiusGrid(const FloatArray& xyz, float radius_m);

    // Calls visit(index, squared_distance) for every point within the radius of `query`
    // (including a point at the query itself).
    template <typename Visit>
    void forEachNeighbour(const float* query, Visit&& visit) const {
        const Eigen::Vector3f q(query[0], query[1], query[2]);
        const Eigen::Vector3i cell = voxelOf(q, inverse_cell_);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const std::int64_t slot = table_.find(voxelKey(cell + Eigen::Vector3i(dx, dy, dz)));
                    if (slot < 0) continue;
                    for (std::uint32_t k = start_[static_cast<std::size_t>(slot)]; k < start_[static_cast<std::size_t>(slot) + 1]; ++k) {
                        const std::uint32_t i = order_[k];
                        const float* p = &xyz_[3 * static_cast<std::size_t>(i)];
                        const float ex = p[0] - q.x(), ey = p[1] - q.y(), ez = p[2] - q.z();
                        const float d2 = ex * ex + ey * ey + ez * ez;
                        if (d2 <= radius2_) visit(i, d2);
                    }
                }
    }

private:
    const FloatArray& xyz_;
    float radius2_;
    float inverse_cell_;
    VoxelTable table_;
    std::vector<std::uint32_t> start_;  // per cell slot: first position in order_ (plus a sentinel)
    std::vector<std::uint32_t> order_;  // point indices grouped by cell
};

}  // namespace mrc::ann
