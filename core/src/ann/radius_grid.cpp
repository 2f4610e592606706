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
        slot[i] = table_.insert(voxelKey(voxelOf(Eigen::Vector3f(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]), inverse_cell_)));
        if (slot[i] == counts.size()) counts.push_back(0);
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

}  // namespace mrc::ann
