// A simulated Meta Quest 3-like depth scanner: the MR-Compare paper's model, for controlled
// benchmarks. Rays are cast against a triangle mesh (Embree 3); each R x R scan taken along a
// trajectory rejects missing, distant, grazing, edge and dropped-out returns, adds axial noise
// σ(d, θ) = β d² + σ0 (1 + α_d d²)(1 + α_θ (θ/θ_max)²) (× γ in a Perlin "bad" region), drags
// depth across boundaries there, quantises, and back-projects under a pose that drifts in bursts.
// Seeded and deterministic.
#pragma once

#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"
#include "mrc/model/triangle_mesh.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace mrc::sim {

// Defaults: the paper's parameter table. The field of view is not in the table; 90 degrees is our
// choice, close to the Quest 3 depth sensor's.
struct DepthScannerParams {
    int resolution = 160;                // R: rays per image side
    double field_of_view_deg = 90.0;
    double max_depth_m = 5.0;            // d_max
    double scan_interval_s = 0.15;       // Δt between scans along the trajectory
    double dropout = 0.005;              // p_drop
    double max_incidence_deg = 90.0;     // θ_max
    double edge_threshold_m = 0.05;      // τ_edge: row-wise depth jump that rejects a return
    double quality_scale_px = 30.0;      // s: spatial scale of the Perlin quality mask
    double bad_threshold = 0.65;         // τ_bad: q above this is a bad region
    double quantisation_m = 0.002;       // Δ_base
    double bad_quantisation_m = 0.01;    // Δ_bad
    double beta = 0.002;                 // β, per m
    double sigma0_m = 0.0015;            // σ0
    double alpha_d = 0.08;               // α_d, per m²
    double alpha_theta = 0.8;            // α_θ
    double bad_gamma = 5.0;              // γ: noise factor in bad regions
    double drag_offset = 0.002;          // neighbour-ray offset for boundary dragging (normalised image units)
    double drag_threshold_m = 0.02;      // local discrepancy that triggers dragging
    double drag_intensity = 0.8;
    double burst_probability = 0.015;    // p_burst per scan
    int burst_min_scans = 2, burst_max_scans = 8;  // L
    double burst_translation_m = 0.01;
    double burst_rotation_deg = 0.25;
    double burst_decay = 0.9;            // ρ
    std::uint64_t seed = 1;
};

// Axial noise standard deviation for a depth and incidence angle, outside bad regions.
double axialNoiseSigma(const DepthScannerParams& params, double depth_m, double incidence_rad);

struct ScanStats {
    std::size_t scans = 0, rays = 0, points = 0;
    std::size_t no_hit = 0, too_far = 0, grazing = 0, edge = 0, dropped = 0, bursts = 0;
    double seconds = 0.0;
};

class DepthScanner {
public:
    explicit DepthScanner(const TriangleMesh& mesh);  // builds the BVH once
    ~DepthScanner();
    DepthScanner(const DepthScanner&) = delete;
    DepthScanner& operator=(const DepthScanner&) = delete;

    // One scan per pose (camera to world; the camera looks along -z with y up, as in OpenGL and
    // OpenXR), accumulated into one cloud in world coordinates.
    PointCloud scan(const std::vector<Pose>& poses, const DepthScannerParams& params = {}, ScanStats* stats = nullptr) const;

    // Nearest hit distance along a world-space ray (infinity when none): for tests and pickers.
    double castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A walk through a room: waypoints on an ellipse at eye height inside `bounds` (y up), looking
// outwards at the walls with a gentle pitch sweep, sampled every scan interval at `speed_mps`.
std::vector<Pose> roomWalk(const Eigen::AlignedBox3d& bounds, double eye_height_m, double duration_s, double interval_s,
                           double speed_mps = 0.5);
// How long roomWalk takes to go once round its ellipse in `bounds`.
double roomWalkLoopSeconds(const Eigen::AlignedBox3d& bounds, double speed_mps = 0.5);

}  // namespace mrc::sim
