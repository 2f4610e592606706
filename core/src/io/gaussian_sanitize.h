// Shared by every splat reader: what to do with values a file should not hold.
#pragma once

#include "mrc/io/read_report.h"
#include "mrc/model/gaussian_cloud.h"

#include <string>

namespace mrc::io {

// Drops splats with any NaN or infinite value (a surfel's third log scale excepted), replaces zero
// quaternions by identity and normalises the rest; reports both with the first index affected.
void sanitizeGaussians(GaussianCloud& cloud, const std::string& path, ReadReport& report);

}  // namespace mrc::io
