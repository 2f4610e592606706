// Leica PTS: the ASCII export of terrestrial laser scanners (Leica Cyclone, FARO Scene, Trimble).
// One or more blocks, each a line with the point count followed by that many lines of
// "x y z [intensity] [r g b]". Intensity is kept as a scalar field named "intensity".
#pragma once

#include "mrc/io/read_report.h"
#include "mrc/model/point_cloud.h"

#include <string>

namespace mrc::pts {

PointCloud readPts(const std::string& path, io::ReadReport& report);
void writePts(const std::string& path, const PointCloud& cloud);

}  // namespace mrc::pts
