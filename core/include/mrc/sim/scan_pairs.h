// Synthetic registration pairs at any scale, for the tests and benchmarks of scale-aware
// registration: a scene mesh (e.g. a procedural room) is scaled by `scale`, and everything that is
// a length (viewpoints, ranges, noise) scales with it, so a 0.25 × room is a tabletop model and a
// 20 × room a 100 m hall. Two kinds of capture:
//  - RGB-D fragments (3DMatch-like): each a fusion of a few depth views swept from one spot,
//    with depth noise growing with the square of the depth, two spots a little apart;
//  - LiDAR-like sweeps: rings of beams about a sensor (a spinning multi-beam scanner: dense along
//    a ring, sparse between rings), from two sensor positions.
// The source is the first capture moved away by a random rigid motion; the truth maps it back.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"
#include "mrc/model/triangle_mesh.h"

#include <cstdint>

namespace mrc::sim {

struct FragmentParams {
    int width_px = 160, height_px = 120;   // rays per view
    double field_of_view_deg = 65.0;       // horizontal
    int views = 5;                          // fused per fragment, swept over `sweep_deg` of azimuth
    double sweep_deg = 50.0;
    double max_range = 6.0;                 // along a ray, scene units before scaling (m for a room)
    double noise_at_unit_depth = 0.0015;    // axial σ at depth 1 (before scaling); σ grows with depth²
    double baseline = 0.35;                 // the two spots this far apart (scene units before scaling)
    double turn_deg = 25.0;                 // ... and looking this much apart
};

struct LidarParams {
    int beams = 32;                         // rings
    double min_elevation_deg = -25.0, max_elevation_deg = 15.0;
    int azimuth_steps = 1024;               // rays per ring
    double max_range = 60.0;                // scene units before scaling
    double noise = 0.01;                    // range σ, scene units before scaling
    double baseline = 0.6;                  // the two sensor positions this far apart
};

struct ScanPair {
    PointCloud source, target;
    Transform source_to_target;  // the truth
};

// Throws ParameterError for a scale that is not positive or an empty mesh.
ScanPair fragmentPair(const TriangleMesh& scene, double scale, std::uint64_t seed, const FragmentParams& params = {});
ScanPair lidarPair(const TriangleMesh& scene, double scale, std::uint64_t seed, const LidarParams& params = {});

// The mesh with every vertex × scale.
TriangleMesh scaledMesh(const TriangleMesh& mesh, double scale);

}  // namespace mrc::sim
