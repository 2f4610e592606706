// How far each point of a registered source lies from the target: the residual map of a result.
// Cloud-to-cloud (nearest target point) or point-to-plane (the target's local plane through the
// nearest points), with the shares within 1, 2 and 5 cm that say "how good" in a user's words.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"

#include <cstdint>
#include <vector>

namespace mrc::registration {

enum class ResidualMode {
    NearestPoint,  // distance to the nearest target point (cloud-to-cloud)
    LocalPlane,    // distance to the plane fitted to the k nearest target points (removes the scan's spacing)
};

struct ResidualParams {
    ResidualMode mode = ResidualMode::NearestPoint;
    int plane_neighbours = 8;       // k for LocalPlane
    float max_distance_m = 1.0f;    // farther residuals are clamped here (a point with no target near)
};

struct Residuals {
    std::vector<float> distance_m;  // one per source point, in metres
    double within_1cm = 0, within_2cm = 0, within_5cm = 0;  // shares in [0, 1]
    double median_m = 0, mean_m = 0;
};

// `source_xyz` in the source's frame (x, y, z per point), moved by `source_to_target` first.
Residuals computeResiduals(const FloatArray& source_xyz, const Transform& source_to_target, const PointCloud& target,
                           const ResidualParams& params = {});

// Counts of distances in `bins` equal bins over [0, range_m]; the last bin takes everything beyond.
std::vector<std::uint32_t> residualHistogram(const std::vector<float>& distance_m, double range_m, int bins);

}  // namespace mrc::registration
