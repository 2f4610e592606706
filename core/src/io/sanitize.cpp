#include "sanitize.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <cmath>
#include <limits>
#include <vector>

namespace mrc::io {

namespace {

struct Tally {
    std::size_t dropped = 0, first_dropped = std::numeric_limits<std::size_t>::max();
    std::size_t repaired = 0, first_repaired = std::numeric_limits<std::size_t>::max();
    Tally merge(const Tally& o) const {
        return {dropped + o.dropped, std::min(first_dropped, o.first_dropped), repaired + o.repaired,
                std::min(first_repaired, o.first_repaired)};
    }
};

}  // namespace

void sanitizeGaussians(GaussianCloud& cloud, const std::string& path, ReadReport& report) {
    const std::size_t n = cloud.size();
    const std::size_t rest_stride = 3 * static_cast<std::size_t>(cloud.shRestPerChannel());
    std::vector<std::uint8_t> keep(n, 1);
    // One parallel pass: check every value, normalise quaternions, repair zero ones.
    const Tally tally = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, 8192), Tally{},
        [&](const tbb::blocked_range<std::size_t>& range, Tally t) {
            for (std::size_t i = range.begin(); i < range.end(); ++i) {
                bool finite = std::isfinite(cloud.opacity_logits[i]);
                for (int k = 0; k < 3; ++k)
                    finite = finite && std::isfinite(cloud.means[3 * i + k]) && std::isfinite(cloud.sh_dc[3 * i + k]) &&
                             (std::isfinite(cloud.log_scales[3 * i + k]) || (cloud.surfels && k == 2));
                const float* rest = cloud.sh_rest.data() + i * rest_stride;
                float sum = 0.0f;  // a NaN or infinity anywhere makes the sum non-finite
                for (std::size_t k = 0; k < rest_stride; ++k) sum += rest[k] * 0.0f;
                finite = finite && std::isfinite(sum);
                float* q = &cloud.rotations[4 * i];
                const float norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                if (!finite || !std::isfinite(norm)) {
                    keep[i] = 0;
                    if (t.dropped++ == 0 || i < t.first_dropped) t.first_dropped = std::min(t.first_dropped, i);
                } else if (norm < 1e-12f) {
                    q[0] = 1.0f;
                    q[1] = q[2] = q[3] = 0.0f;
                    ++t.repaired;
                    t.first_repaired = std::min(t.first_repaired, i);
                } else {
                    const float inverse = 1.0f / norm;
                    for (int k = 0; k < 4; ++k) q[k] *= inverse;
                }
            }
            return t;
        },
        [](const Tally& a, const Tally& b) { return a.merge(b); });
    if (tally.dropped) {
        cloud.compact(keep);
        report.warn(path + ": splat " + std::to_string(tally.first_dropped) + ": dropped " + std::to_string(tally.dropped) +
                    " splats with NaN or infinite values (this is the first)");
    }
    if (tally.repaired)
        report.warn(path + ": splat " + std::to_string(tally.first_repaired) + ": " + std::to_string(tally.repaired) +
                    " splats had a zero rotation quaternion, replaced by identity (this is the first)");
}

void dropNonFinitePoints(PointCloud& cloud, const std::string& path, const char* element, ReadReport& report) {
    const std::size_t n = cloud.size();
    std::vector<std::uint8_t> keep(n, 1);
    std::size_t dropped = 0, first = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(cloud.positions[3 * i]) || !std::isfinite(cloud.positions[3 * i + 1]) ||
            !std::isfinite(cloud.positions[3 * i + 2])) {
            if (dropped++ == 0) first = i;
            keep[i] = 0;
        }
    if (!dropped) return;
    cloud.compact(keep);
    report.warn(path + ": " + element + " " + std::to_string(first) + ": dropped " + std::to_string(dropped) +
                " points with NaN or infinite coordinates (this is the first)");
}

}  // namespace mrc::io
