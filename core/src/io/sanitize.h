// Shared by the readers: what to do with values a file should not hold (NaN, infinity, zero quaternions).
#pragma once

#include "mrc/io/read_report.h"
#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"

#include <string>

namespace mrc::io {

// Drops splats with any NaN or infinite value (a surfel's third log scale excepted), replaces zero
// quaternions by identity and normalises the rest; reports both with the first index affected.
void sanitizeGaussians(GaussianCloud& cloud, const std::string& path, ReadReport& report);

// Drops points with a NaN or infinite coordinate (organised scans mark missing returns so) and
// reports how many, naming the first as "<element> <index>".
void dropNonFinitePoints(PointCloud& cloud, const std::string& path, const char* element, ReadReport& report);

}  // namespace mrc::io
