// Which places lie near a target cloud, for the verdict's searches over moved placements (shifts
// in pose_constraint, turns in turn_search): a share of points near the target costs one lookup
// per point, where a nearest-neighbour query would cost a tree descent.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/util/voxel_grid.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <vector>

namespace mrc::registration {

// Which places lie near the target: each target point's voxel of `cell_m` and its 26 neighbours,
// so that a point counts as near within one to two cells. A bit grid over the target's bounds
// where that is small (a room at 2.5 cm: 2 M cells, 256 KB; a lookup is an index and a bit test),
// else a hash of the occupied cells (a 100 m LiDAR scan).
class Occupancy {
public:
    Occupancy(const PointCloud& target, double cell_m) : inverse_(static_cast<float>(1.0 / cell_m)) {
        for (std::size_t i = 0; i < target.size(); ++i) bounds_.extend(target.position(i));
        lo_ = voxelOf(bounds_.min(), inverse_) - Eigen::Vector3i::Ones();
        dims_ = voxelOf(bounds_.max(), inverse_) - lo_ + Eigen::Vector3i::Constant(2);
        const double cells = static_cast<double>(dims_.x()) * dims_.y() * dims_.z();
        dense_ = cells <= kMaxDenseCells;
        if (dense_) bits_.assign(static_cast<std::size_t>(cells / 64) + 1, 0);
        else table_ = std::make_unique<VoxelTable>(27 * target.size() / 4 + 16);
        for (std::size_t i = 0; i < target.size(); ++i) {
            const Eigen::Vector3i v = voxelOf(target.position(i), inverse_);
            for (int dx = -1; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dz = -1; dz <= 1; ++dz) mark(v + Eigen::Vector3i(dx, dy, dz));
        }
    }
    // The share of `points`, each moved by `shift`, that lie near the target.
    double share(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& shift) const {
        std::size_t near = 0;
        for (const Eigen::Vector3f& p : points) near += occupied(voxelOf(p + shift, inverse_));
        return points.empty() ? 0.0 : static_cast<double>(near) / static_cast<double>(points.size());
    }
    const Eigen::AlignedBox3f& bounds() const { return bounds_; }  // the target's

private:
    static constexpr double kMaxDenseCells = 64.0 * 1024 * 1024;  // 8 MB of bits
    std::int64_t index(const Eigen::Vector3i& v) const {
        const Eigen::Vector3i d = v - lo_;
        if ((d.array() < 0).any() || (d.array() >= dims_.array()).any()) return -1;
        return (static_cast<std::int64_t>(d.z()) * dims_.y() + d.y()) * dims_.x() + d.x();
    }
    void mark(const Eigen::Vector3i& v) {
        if (!dense_) {
            table_->insert(voxelKey(v));
            return;
        }
        const std::int64_t i = index(v);
        if (i >= 0) bits_[static_cast<std::size_t>(i) >> 6] |= std::uint64_t(1) << (i & 63);
    }
    bool occupied(const Eigen::Vector3i& v) const {
        if (!dense_) return table_->find(voxelKey(v)) >= 0;
        const std::int64_t i = index(v);
        return i >= 0 && (bits_[static_cast<std::size_t>(i) >> 6] >> (i & 63)) & 1;
    }
    float inverse_;
    Eigen::AlignedBox3f bounds_;
    Eigen::Vector3i lo_, dims_;
    bool dense_ = false;
    std::vector<std::uint64_t> bits_;
    std::unique_ptr<VoxelTable> table_;
};

}  // namespace mrc::registration
