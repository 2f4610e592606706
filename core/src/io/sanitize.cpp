#include "sanitize.h"

#include "mrc/util/float_bits.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>
#include <algorithm>
#include <vector>

namespace mrc::io {

GaussianSanitizer::GaussianSanitizer(GaussianCloud& cloud) : cloud_(cloud), keep_(cloud.size(), 1) {}

namespace {

// 1 for a NaN or infinite value, else 0.
inline std::uint32_t nonFinite(float v) { return nonFiniteBit31(v) >> 31; }

// Eight independent lanes so the loop vectorises without reassociating anything (measured: this
// function's share of a 1 M splat PLY parse 12 % -> 7 % against an exponent compare per value).
std::uint32_t anyNonFinite(const float* values, std::size_t count) {
    std::uint32_t lanes[8] = {};
    std::size_t k = 0;
    for (; k + 8 <= count; k += 8)
        for (int lane = 0; lane < 8; ++lane) lanes[lane] |= nonFiniteBit31(values[k + lane]);
    std::uint32_t any = 0;
    for (; k < count; ++k) any |= nonFiniteBit31(values[k]);
    for (const std::uint32_t lane : lanes) any |= lane;
    return any >> 31;
}

}  // namespace

void GaussianSanitizer::check(std::size_t first, std::size_t last, bool sh_rest_finite) {
    GaussianCloud& cloud = cloud_;
    const std::size_t rest_stride = 3 * static_cast<std::size_t>(cloud.shRestPerChannel());
    const std::size_t n = last - first;
    // Almost every file is clean: test each array's range as a whole first (long vectorised
    // loops) and go splat by splat only where that finds something.
    const bool all_finite =
        !(anyNonFinite(cloud.opacity_logits.data() + first, n) | anyNonFinite(cloud.means.data() + 3 * first, 3 * n) |
          anyNonFinite(cloud.sh_dc.data() + 3 * first, 3 * n) | (sh_rest_finite ? 0u : anyNonFinite(cloud.sh_rest.data() + rest_stride * first, rest_stride * n)) |
          (cloud.surfels ? 0u : anyNonFinite(cloud.log_scales.data() + 3 * first, 3 * n)));
    auto splatIsFinite = [&](std::size_t i) {
        if (all_finite) return true;
        std::uint32_t bad = nonFinite(cloud.opacity_logits[i]);
        for (int k = 0; k < 3; ++k) bad |= nonFinite(cloud.means[3 * i + k]) | nonFinite(cloud.sh_dc[3 * i + k]);
        bad |= nonFinite(cloud.log_scales[3 * i]) | nonFinite(cloud.log_scales[3 * i + 1]);
        if (!cloud.surfels) bad |= nonFinite(cloud.log_scales[3 * i + 2]);  // a surfel's is -inf
        return !(bad | anyNonFinite(cloud.sh_rest.data() + i * rest_stride, rest_stride));
    };
    std::size_t dropped = 0, first_dropped = kNone, repaired = 0, first_repaired = kNone;
    for (std::size_t i = first; i < last; ++i) {
        // A surfel's first two log scales are checked here; its third is -inf by design.
        const bool finite = splatIsFinite(i) && (!cloud.surfels || !(nonFinite(cloud.log_scales[3 * i]) | nonFinite(cloud.log_scales[3 * i + 1])));
        float* q = &cloud.rotations[4 * i];
        const float norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        if (!finite || !std::isfinite(norm)) {
            keep_[i] = 0;
            if (dropped++ == 0) first_dropped = i;
        } else if (norm < 1e-12f) {
            q[0] = 1.0f;
            q[1] = q[2] = q[3] = 0.0f;
            if (repaired++ == 0) first_repaired = i;
        } else {
            const float inverse = 1.0f / norm;
            for (int k = 0; k < 4; ++k) q[k] *= inverse;
        }
    }
    if (!dropped && !repaired) return;
    const std::lock_guard lock(mutex_);
    dropped_ += dropped;
    first_dropped_ = std::min(first_dropped_, first_dropped);
    repaired_ += repaired;
    first_repaired_ = std::min(first_repaired_, first_repaired);
}

void GaussianSanitizer::finish(const std::string& path, ReadReport& report) {
    if (dropped_) {
        cloud_.compact(keep_);
        report.warn(sentence("ReadWarning", "%1: splat %2: dropped %3 splats with NaN or infinite values (this is the first)")
                        .with(path, first_dropped_, dropped_));
    }
    if (repaired_)
        report.warn(sentence("ReadWarning", "%1: splat %2: %3 splats had a zero rotation quaternion, replaced by identity (this is the first)")
                        .with(path, first_repaired_, repaired_));
}

void sanitizeGaussians(GaussianCloud& cloud, const std::string& path, ReadReport& report) {
    GaussianSanitizer sanitizer(cloud);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cloud.size(), 8192),
                      [&](const tbb::blocked_range<std::size_t>& range) { sanitizer.check(range.begin(), range.end()); });
    sanitizer.finish(path, report);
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
    report.warn(sentence("ReadWarning", "%1: %2 %3: dropped %4 points with NaN or infinite coordinates (this is the first)")
                    .with(path, element, first, dropped));
}

}  // namespace mrc::io
