// Settings for the shared real pairs that the paper's defaults do not fit, used by the accuracy
// test (tests/unit/test_pipeline.cpp) and the benchmark (tests/bench/bench_registration.cpp).
#pragma once

#include "mrc/registration/pipeline.h"

namespace mrc::test {

// PCL's K-FPCS test pair: keypoints (1 318 / 1 123, median spacing 0.3 m) detected in two scans
// of an office, so no point has a twin in the other cloud. The paper's radii (0.4 / 0.8 m at a
// 0.1 m voxel) see two or three neighbours here; these are scaled to the spacing, and the other
// settings follow from what keypoints are: no downsampling, no density filter, no mutual or
// ratio test (one good match each is rare), point-to-point ICP (keypoints are not a surface) and
// fitness counted at the spacing. Neighbouring settings (normals 2-3 m, FPFH 4-6 m, β 0.3-0.5 m,
// ICP or VGICP, 0.5-1 m correspondences) land within 1° / 7 cm too.
inline registration::PipelineParams officeKeypointParams() {
    registration::PipelineParams p = registration::preset("paper-realworld");
    p.source.crop_radius_m = 100.0;
    p.source.density_min_points = 1;
    p.target.density = false;
    p.features.voxel_m = 0.05;
    p.features.normal_radius_m = 3.0;
    p.features.fpfh_radius_m = 6.0;
    p.features.match.mutual = false;
    p.tls.noise_bound_m = 0.3;
    p.fine.method = registration::FineMethod::IcpPointToPoint;
    p.fine.max_correspondence_m = 0.5;
    p.fine_voxel_m = 0.05;
    p.fitness_distance_m = 0.3;
    return p;
}

}  // namespace mrc::test
