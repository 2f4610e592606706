// The built-in sample `mrcompare demo` works on: a small furnished room, "scanned" as a noisy point
// set, and a 3DGS-like reconstruction of the same surfaces, sampled independently and moved by a
// known rigid transform. Deterministic for a seed.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"

#include <cstdint>
#include <string>

namespace mrc::sample {

struct SampleSceneParams {
    std::uint64_t seed = 7;
    double room_width_m = 4.0;   // x
    double room_depth_m = 3.0;   // z
    double room_height_m = 2.6;  // y (up)
    std::size_t scan_points = 60000;
    double scan_noise_m = 0.003;          // axial noise of the simulated depth scan
    std::size_t splats = 40000;
    double splat_position_noise_m = 0.004;
    double floater_fraction = 0.03;       // near-spherical splats floating in the room
    // Where the reconstruction sits relative to the scan (the registration's ground truth is the
    // inverse: it maps the reconstruction back onto the scan).
    double offset_rotation_deg = 25.0;
    double offset_translation_m = 0.4;
};

struct SampleScene {
    PointCloud scan;                  // in the room (scan) frame, metres, y up
    GaussianCloud reconstruction;     // in its own frame
    Transform reconstruction_to_scan; // ground truth
};

SampleScene generateSampleScene(const SampleSceneParams& params = {});

// Writes scan.ply, reconstruction.ply and ground_truth.json into `folder` (created if missing) and
// returns their paths in that order.
struct SampleSceneFiles {
    std::string scan, reconstruction, ground_truth;
};
SampleSceneFiles writeSampleScene(const SampleScene& scene, const std::string& folder);

}  // namespace mrc::sample
