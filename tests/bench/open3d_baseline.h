// Open3D 0.16's registration pipelines as a benchmark baseline, behind a plain interface so that
// Open3D's headers (and its Eigen configuration) stay in one translation unit.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"

namespace mrc::bench {

// The baselines' settings, the same for PCL's pipeline and Open3D's. The defaults are the issue's
// measurement: voxel 0.1 m, normals 0.4 m, FPFH 0.8 m, RANSAC 0.25 m, FGR 0.05 m, ICP/GICP 0.2 m.
struct BaselineSettings {
    double voxel_m = 0.1, normal_radius_m = 0.4, fpfh_radius_m = 0.8;
    bool mutual = true;                 // Open3D's RANSAC: mutual feature matches only
    double ransac_distance_m = 0.25;    // a RANSAC inlier's largest distance
    double fgr_distance_m = 0.05;       // FGR's maximum correspondence distance
    double fine_distance_m = 0.2;       // ICP / GICP correspondence distance
};

struct BaselineRun {
    Transform transform;
    double fpfh_seconds = 0, coarse_seconds = 0, fine_seconds = 0, total_seconds = 0;
};

// Voxel grid, normals, FPFH; RANSAC (edge-length and distance checkers) or FGR; point-to-point ICP.
BaselineRun open3dPipeline(const PointCloud& source, const PointCloud& target, bool use_fgr,
                           const BaselineSettings& settings = {});

}  // namespace mrc::bench
