// Open3D 0.16's registration pipelines as a benchmark baseline, behind a plain interface so that
// Open3D's headers (and its Eigen configuration) stay in one translation unit.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"

namespace mrc::bench {

struct BaselineRun {
    Transform transform;
    double fpfh_seconds = 0, coarse_seconds = 0, fine_seconds = 0, total_seconds = 0;
};

// Voxel 0.1 m, normals 0.4 m, FPFH 0.8 m; RANSAC (mutual, 0.25 m, edge-length and distance
// checkers) or FGR (0.05 m); point-to-point ICP (0.2 m) — the settings of the measurement.
BaselineRun open3dPipeline(const PointCloud& source, const PointCloud& target, bool use_fgr);

}  // namespace mrc::bench
