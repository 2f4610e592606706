// Fixed-radius neighbour search on a voxel grid whose cells are as large as the radius: a query
// looks at 27 cells. For the radius searches of normals and FPFH on voxel-downsampled clouds this
// is several times faster than a k-d tree, and it is built in O(N).
#pragma once

#include "mrc/util/large_array.h"
#include "mrc/util/voxel_grid.h"

#include <cstdint>
#include <span>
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
                    if (slot >= 0) scan(q, start_[static_cast<std::size_t>(slot)], start_[static_cast<std::size_t>(slot) + 1], visit);
                }
    }

    // Calls visit(j, squared_distance) for the neighbours j of point i that come after it: in
    // its own cell those later in order(), in the other cells those of the 13 cells in the
    // forward half of its 26 neighbours. Over all i, each unordered pair of points within the
    // radius is visited exactly once, at half the cost of full queries.
    template <typename Visit>
    void forEachLaterNeighbour(std::uint32_t i, Visit&& visit) const {
        const float* p = &xyz_[3 * static_cast<std::size_t>(i)];
        const Eigen::Vector3f q(p[0], p[1], p[2]);
        const Eigen::Vector3i cell = voxelOf(q, inverse_cell_);
        const std::int64_t own = table_.find(voxelKey(cell));
        scan(q, position_[i] + 1, start_[static_cast<std::size_t>(own) + 1], visit);
        for (int dz = 0; dz <= 1; ++dz)
            for (int dy = dz ? -1 : 0; dy <= 1; ++dy)
                for (int dx = (dz || dy) ? -1 : 1; dx <= 1; ++dx) {
                    const std::int64_t slot = table_.find(voxelKey(cell + Eigen::Vector3i(dx, dy, dz)));
                    if (slot >= 0) scan(q, start_[static_cast<std::size_t>(slot)], start_[static_cast<std::size_t>(slot) + 1], visit);
                }
    }

    // Cell by cell: the points of one cell share their candidates (the points of the cell and
    // its 26 neighbours, a superset of each one's neighbours within the radius), so a caller that
    // walks cells gathers them once per cell, contiguously, instead of per point.
    struct Candidates {
        std::vector<std::uint32_t> index;
        std::vector<float> x, y, z;
    };
    std::size_t cellCount() const { return cells_.size(); }
    float radiusSquared() const { return radius2_; }
    // The indices of cell c's points.
    std::span<const std::uint32_t> cellPoints(std::size_t c) const {
        return {order_.data() + start_[c], order_.data() + start_[c + 1]};
    }
    void gatherCandidates(std::size_t c, Candidates& out) const;

    // Point indices grouped by cell (cells in order of first occupancy, points in input order
    // within a cell). A cloud copied in this order gives a grid whose order is the identity and
    // whose neighbours lie close in memory.
    const std::vector<std::uint32_t>& order() const { return order_; }

private:
    // Visits the points at positions [first, last) of order_ that lie within the radius of q.
    template <typename Visit>
    void scan(const Eigen::Vector3f& q, std::uint32_t first, std::uint32_t last, Visit& visit) const {
        for (std::uint32_t k = first; k < last; ++k) {
            const float* p = &grouped_xyz_[3 * static_cast<std::size_t>(k)];
            const float ex = p[0] - q.x(), ey = p[1] - q.y(), ez = p[2] - q.z();
            const float d2 = ex * ex + ey * ey + ez * ez;
            if (d2 <= radius2_) visit(order_[k], d2);
        }
    }

    const FloatArray& xyz_;
    float radius2_;
    float inverse_cell_;
    VoxelTable table_;
    std::vector<std::uint32_t> start_;  // per cell slot: first position in order_ (plus a sentinel)
    std::vector<std::uint32_t> order_;     // point indices grouped by cell
    std::vector<std::uint32_t> position_;  // per point: its position in order_
    // The points' coordinates in order_'s sequence: a cell's candidates are read contiguously,
    // not through the index (features of the room 0.16 → 0.13 s, covariances of 55 k points 0.074 → 0.065 s).
    FloatArray grouped_xyz_;
    std::vector<Eigen::Vector3i> cells_;  // per cell slot: its integer coordinates
};

}  // namespace mrc::ann
