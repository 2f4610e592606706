#include "mrc/ann/radius_grid.h"

#include "mrc/util/error.h"

#include <cstring>

namespace mrc::ann {

RadiusGrid::RadiusGrid(const FloatArray& xyz, float radius_m)
    : xyz_(xyz), radius2_(radius_m * radius_m), inverse_cell_(1.0f / radius_m), table_(xyz.size() / 30 + 16) {
    if (!(radius_m > 0) || !std::isfinite(radius_m)) throw ParameterError("search radius must be a positive number of metres");
    const std::size_t n = xyz.size() / 3;
    std::vector<std::uint32_t> slot(n);
    std::vector<std::uint32_t> counts;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3i cell = voxelOf(Eigen::Vector3f(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]), inverse_cell_);
        slot[i] = table_.insert(voxelKey(cell));
        if (slot[i] == counts.size()) {
            counts.push_back(0);
            cells_.push_back(cell);
        }
        ++counts[slot[i]];
    }
    start_.assign(counts.size() + 1, 0);
    for (std::size_t c = 0; c < counts.size(); ++c) start_[c + 1] = start_[c] + counts[c];
    order_.resize(n);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    position_.resize(n);
    grouped_xyz_.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        position_[i] = fill[slot[i]]++;
        order_[position_[i]] = static_cast<std::uint32_t>(i);
        std::memcpy(&grouped_xyz_[3 * std::size_t(position_[i])], &xyz[3 * i], 12);
    }
}

void RadiusGrid::gatherCandidates(std::size_t c, Candidates& out) const {
    out.index.clear();
    out.x.clear();
    out.y.clear();
    out.z.clear();
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const std::int64_t slot = table_.find(voxelKey(cells_[c] + Eigen::Vector3i(dx, dy, dz)));
                if (slot < 0) continue;
                for (std::uint32_t k = start_[static_cast<std::size_t>(slot)]; k < start_[static_cast<std::size_t>(slot) + 1]; ++k) {
                    out.index.push_back(order_[k]);
                    out.x.push_back(grouped_xyz_[3 * std::size_t(k)]);
                    out.y.push_back(grouped_xyz_[3 * std::size_t(k) + 1]);
                    out.z.push_back(grouped_xyz_[3 * std::size_t(k) + 2]);
                }
            }
}

}  // namespace mrc::ann
