// The MR-Compare registration pipeline: source filters, downsampling, FPFH matching, a coarse
// estimate, a fine refinement, then metrics and an honest verdict. T_total = ΔT_fine · T_coarse.
// Parameters default to the paper's real-world setting.
#pragma once

#include "mrc/model/scene.h"
#include "mrc/registration/auto_scale.h"
#include "mrc/registration/coarse.h"
#include "mrc/registration/fine.h"
#include "mrc/registration/matching.h"
#include "mrc/registration/pose_constraint.h"
#include "mrc/registration/turn_search.h"
#include "mrc/registration/tls_clique.h"

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Geometry>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mrc::registration {

enum class CoarseMethod { TlsClique, TurboClique, Ransac, Fgr, None };
const char* toString(CoarseMethod method);
CoarseMethod coarseMethodFromString(const std::string& name);  // "tls", "turbo", "ransac", "fgr", "none"

struct PipelineParams {
    // Whether the lengths below are scaled to the data (see auto_scale.h). They are the paper's,
    // for a room; auto multiplies them all by one power of two.
    ScaleParams scale;
    struct SourceFilters {
        bool enabled = true;
        double crop_radius_m = 10.0;                      // about the crop centre (paper: 10 m about the model's origin)
        Eigen::Vector3d crop_centre_m = Eigen::Vector3d::Zero();  // in the source's own frame
        std::optional<Eigen::AlignedBox3d> box_m;         // a region of interest in the source's frame (none: no box)
        double density_cell_m = 0.2;                      // voxel-hash density filter (paper: 0.2 m ...
        int density_min_points = 3;                       // ... and 3 points)
        double tau = -1.0;                                // anisotropy threshold; negative = auto (median ρ)
        double min_opacity = 0.0;                         // optional opacity threshold (0 = off)
        // Meshes: this many area-weighted samples of the surface (0 = the vertices). Not the paper's
        // (its sources were splats): a room mesh from RealityScan or Polycam has large flat
        // triangles whose few vertices carry no surface (the habitat room: 170 vertices). 200 000
        // samples over a room's ~100 m² are ~2 cm apart, well below the 0.1 m feature voxel; a
        // small model gets denser, which the voxel grid evens out.
        std::size_t mesh_surface_samples = 200000;
    } source;
    struct TargetFilters {
        bool density = true;                              // transient returns of headset scans
        double density_cell_m = 0.2;
        int density_min_points = 3;
    } target;
    struct Features {
        double voxel_m = 0.1;                             // paper: 0.1 m
        double normal_radius_m = 0.4;                     // paper: 0.4 m
        double fpfh_radius_m = 0.8;                       // paper: 0.8 m
        // Descriptors for at most this many keypoints per cloud, an even share of them (0 = all).
        // The coarse stage needs a few hundred right matches, not one every 10 cm of a large room:
        // on a 10 × 8 m room (52 k scan keypoints at 0.1 m) features and matching took 0.52 s of
        // 0.85 s. A coarser voxel instead moved the keypoints by more than the noise bound
        // (clique 313 -> 34); an even share keeps their positions.
        std::size_t max_keypoints = 20000;
        MatchParams match;
    } features;
    CoarseMethod coarse = CoarseMethod::TlsClique;
    TlsCliqueParams tls;
    TurboCliqueParams turbo;
    RansacParams ransac;
    FgrParams fgr;
    bool fine_enabled = true;
    FineParams fine;
    // Both clouds are downsampled to this for the fine stage. Measured on the 1.5 M / 1.0 M
    // synthetic room: 0.05 m gave 0.6 mm in 0.36 s, 0.08 m 0.9 mm in 0.15 s, 0.1 m 1.1 mm in 0.11 s.
    double fine_voxel_m = 0.08;
    double fitness_distance_m = 0.05;                     // a source point within this of the target is an inlier
    double min_fitness = 0.3;                             // below this share the result is invalid
    // Whether the inliers hold the pose in every direction (a slide along walls reads doubtful).
    PoseConstraintParams constraint;
    // Whether a turned placement fits clearly better (a room's symmetries; see turn_search.h).
    TurnSearchParams turns;
    // When a run is invalid (not cancelled), try again: at twice and at half the scale, then with
    // RANSAC as the coarse stage, keeping the best valid attempt. Every attempt is recorded.
    // Off by default on the CLI (`--retry`), on in the studio.
    struct Retry {
        bool enabled = false;
        int max_attempts = 4;  // the first run included
    } retry;
};

// Named presets: "auto" (the default: the paper's real-world values, scaled to the data),
// "paper-realworld" (the same values, never scaled), "paper-replica" (simulated scans: no target
// density filter, tighter noise bound; not scaled), "fast" (coarser voxels, fewer correspondences),
// "robust" (larger noise bound and correspondence budget); fast and robust scale as auto does.
PipelineParams preset(const std::string& name);
std::vector<std::string> presetNames();

struct StageTiming {
    std::string stage;
    double seconds = 0.0;
};

struct RegistrationResult {
    Transform transform;         // maps the source into the target frame
    Transform coarse_transform;
    Validity validity;
    double fitness = 0.0;        // share of fine-stage source points within fitness_distance_m of the target
    double inlier_rmse_m = 0.0;  // RMS distance of those points
    std::size_t source_points = 0, source_after_filters = 0, target_points = 0, target_after_filters = 0;
    std::size_t source_outside_crop = 0;  // source points the radius crop left out (said in summaries: a crop can cut a room)
    std::size_t source_keypoints = 0, target_keypoints = 0, correspondences = 0, coarse_inliers = 0;
    // The keypoints that got descriptors (source, target): all of them, or an even share of at
    // most features.max_keypoints each.
    std::pair<std::size_t, std::size_t> described_keypoints{0, 0};
    TlsCliqueReport tls;
    MatchStats matching;
    std::vector<FineIteration> fine_history;
    double fine_preparation_seconds = 0, fine_iteration_seconds = 0;  // the fine stage's split (its downsampling aside)
    // The coarse stage's input and verdict, for drawing: keypoint pairs (source frame, target
    // frame) and which of them the estimate kept.
    Correspondences coarse_correspondences;
    std::vector<std::uint32_t> coarse_inlier_indices;
    PoseConstraint constraint;   // how firmly the inliers hold the final pose (see pose_constraint.h)
    // The turned placements tried (turn_search.h): each candidate's fitness once refined, and
    // which was taken (-1: none; the result then is the registration's own placement).
    struct TurnCheck {
        TurnSearch search;
        std::vector<double> refined_fitness;  // one per search.candidates
        int taken = -1;                       // the last taken, when several were
        int turns_taken = 0;
        double fitness_before = 0.0;
        Transform transform_before;
        // A turned placement elsewhere that fits nearly as well as the result (the verdict is then
        // doubtful): its index into search.candidates, -1 when there is none.
        int alike = -1;
    } turns;
    std::vector<StageTiming> timings;
    double total_seconds = 0.0;
    float tau_used = 0.0f;
    // The scale chosen and the parameters the run used (the given ones with auto's lengths); set
    // by registerAssets. Documents write these, not the ones asked for.
    ScaleChoice scale;
    std::optional<PipelineParams> parameters_used;
    // With retries: every attempt in order (the first run first), and which one is the result.
    struct Attempt {
        Message change;           // "as asked", "twice the scale (voxel 0.2 m)", "coarse stage RANSAC", ...
        std::string status;       // verdictStatus
        double fitness = 0.0;
        double voxel_m = 0.0;
        double seconds = 0.0;
        Message reason;           // the first reason, for an attempt that failed
    };
    std::vector<Attempt> attempts;
    int chosen_attempt = 0;
};

// Stage names reported to progress: "scale", "filter", "downsample", "features", "match", "coarse", "fine",
// "verdict".
// Return false to cancel: the result is returned invalid with the reason "cancelled".
using PipelineProgress = std::function<bool(const std::string& stage, double fraction)>;

// The source is a reconstruction (Gaussian centres, mesh vertices or a point cloud); the target a
// scan. With `initial` (and coarse = None) the fine stage starts there.
RegistrationResult registerAssets(const AssetData& source, const PointCloud& target, const PipelineParams& params = {},
                                  const Transform& initial = {}, const PipelineProgress& progress = {});
// The same for a source held on its own: without these, passing a GaussianCloud would build a
// temporary AssetData, a copy of every splat (about 50 ms for a million at SH degree 3).
RegistrationResult registerAssets(const GaussianCloud& source, const PointCloud& target, const PipelineParams& params = {},
                                  const Transform& initial = {}, const PipelineProgress& progress = {});
RegistrationResult registerAssets(const PointCloud& source, const PointCloud& target, const PipelineParams& params = {},
                                  const Transform& initial = {}, const PipelineProgress& progress = {});
RegistrationResult registerAssets(const TriangleMesh& source, const PointCloud& target, const PipelineParams& params = {},
                                  const Transform& initial = {}, const PipelineProgress& progress = {});

// The points the pipeline registers after its filters, as a step of their own (benchmarks give
// baselines the same input): the splats' centres that survive the source filters (`tau_used`
// receives the anisotropy threshold applied, `outside_crop` how many the radius crop left out), and
// the scan after the target's density filter.
PointCloud sourcePointsAfterFilters(const GaussianCloud& splats, const PipelineParams::SourceFilters& filters,
                                    float* tau_used = nullptr, std::size_t* outside_crop = nullptr);
PointCloud targetPointsAfterFilters(const PointCloud& scan, const PipelineParams::TargetFilters& filters);

// The parameters a run used: its parameters_used, or `asked` for a result made some other way.
const PipelineParams& parametersUsed(const RegistrationResult& result, const PipelineParams& asked);

nlohmann::json toJson(const PipelineParams& params);
nlohmann::json toJson(const ScaleChoice& choice);
// The result document (schema "mrcompare.registration/1", see docs/registration-result.md), with
// the parameters the run used (parametersUsed).
nlohmann::json toJson(const RegistrationResult& result, const PipelineParams& asked);

}  // namespace mrc::registration
