// Shared by the readers: what to do with values a file should not hold (NaN, infinity, zero quaternions).
#pragma once

#include "mrc/io/read_report.h"
#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"

#include <cstdint>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

namespace mrc::io {

// Checks and repairs decoded splats range by range, so that a reader can do it while a range's
// records are still in cache. Ranges may be checked concurrently; finish() drops the bad splats
// and reports, once every range has been checked.
class GaussianSanitizer {
public:
    explicit GaussianSanitizer(GaussianCloud& cloud);
    // `sh_rest_finite`: the caller already knows the range's higher SH coefficients are finite.
    void check(std::size_t first, std::size_t last, bool sh_rest_finite = false);
    void finish(const std::string& path, ReadReport& report);

private:
    static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    GaussianCloud& cloud_;
    std::vector<std::uint8_t> keep_;  // 0 for a splat to drop
    std::mutex mutex_;                // guards the counts below
    std::size_t dropped_ = 0, first_dropped_ = kNone;
    std::size_t repaired_ = 0, first_repaired_ = kNone;
};

// Drops splats with any NaN or infinite value (a surfel's third log scale excepted), replaces zero
// quaternions by identity and normalises the rest; reports both with the first index affected.
void sanitizeGaussians(GaussianCloud& cloud, const std::string& path, ReadReport& report);

// Drops points with a NaN or infinite coordinate (organised scans mark missing returns so) and
// reports how many, naming the first as "<element> <index>".
void dropNonFinitePoints(PointCloud& cloud, const std::string& path, const char* element, ReadReport& report);

}  // namespace mrc::io
