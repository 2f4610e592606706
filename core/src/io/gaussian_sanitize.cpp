#include "gaussian_sanitize.h"

#include <cmath>
#include <vector>

namespace mrc::io {

void sanitizeGaussians(GaussianCloud& cloud, const std::string& path, ReadReport& report) {
    const std::size_t n = cloud.size();
    std::vector<std::uint8_t> keep(n, 1);
    std::size_t dropped = 0, first_dropped = 0, repaired = 0, first_repaired = 0;
    const std::size_t rest_stride = 3 * static_cast<std::size_t>(cloud.shRestPerChannel());
    for (std::size_t i = 0; i < n; ++i) {
        bool finite = std::isfinite(cloud.opacity_logits[i]);
        for (int k = 0; k < 3; ++k)
            finite = finite && std::isfinite(cloud.means[3 * i + k]) && std::isfinite(cloud.sh_dc[3 * i + k]) &&
                     (std::isfinite(cloud.log_scales[3 * i + k]) || (cloud.surfels && k == 2));
        for (std::size_t k = 0; k < rest_stride && finite; ++k) finite = std::isfinite(cloud.sh_rest[i * rest_stride + k]);
        float* q = &cloud.rotations[4 * i];
        const float norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        finite = finite && std::isfinite(norm);
        if (!finite) {
            if (dropped++ == 0) first_dropped = i;
            keep[i] = 0;
            continue;
        }
        if (norm < 1e-12f) {
            if (repaired++ == 0) first_repaired = i;
            q[0] = 1.0f;
            q[1] = q[2] = q[3] = 0.0f;
        } else {
            for (int k = 0; k < 4; ++k) q[k] /= norm;
        }
    }
    if (dropped) {
        cloud.compact(keep);
        report.warn(path + ": splat " + std::to_string(first_dropped) + ": dropped " + std::to_string(dropped) +
                    " splats with NaN or infinite values (this is the first)");
    }
    if (repaired)
        report.warn(path + ": splat " + std::to_string(first_repaired) + ": " + std::to_string(repaired) +
                    " splats had a zero rotation quaternion, replaced by identity (this is the first)");
}

}  // namespace mrc::io
