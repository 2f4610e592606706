// The controlled benchmark's evaluation protocol (the paper's): a procedural scene, a simulated
// headset scan along a walk, a synthetic reconstruction in an unknown SfM frame; the SfM
// trajectory is aligned to the truth by Umeyama Sim(3) only to recover the scale, the scaled
// reconstruction is registered to the scan, the estimated transform is applied to every estimated
// camera pose, and the per-pose errors decide success (<= 5 cm and <= 5 degrees).
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"
#include "mrc/sim/synthetic_reconstruction.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace mrc::eval {

// What is fixed for a (scene, seed, profile): the room, its scan and the reconstruction.
struct ControlledSceneParams {
    std::string scene = "office";       // a procedural room (sim::sceneNames()), or the label of scene_file
    // A room mesh of the user's own (glTF, OBJ, PLY, ...: a Replica or ScanNet room), read into
    // the world frame (metres, +y up, as the studio reads it); empty: the procedural `scene`.
    std::string scene_file;
    std::uint64_t seed = 1;
    sim::SplatProfile profile = sim::SplatProfile::Mcmc;
    std::size_t splats = 60000;
    double walk_seconds = 6.0;          // one scan every 0.15 s along the walk
};

// What is varied per run on the same prepared scene.
struct ControlledRunParams {
    std::string method = "tls+vgicp";   // "<coarse>+<fine>" or a fine method alone ("vgicp")
    bool filters = true;                // radius crop + density (the anisotropy filter follows tau)
    double tau = -1.0;                  // anisotropy threshold; negative = auto (median); 1 = off
    bool retry = false;                 // the pipeline's retries when a run is invalid (as the studio runs)
};

struct ControlledCase : ControlledSceneParams, ControlledRunParams {};

// A scene ready for any number of registrations.
struct PreparedControlledScene {
    ControlledSceneParams params;
    std::vector<Pose> true_poses;       // camera to world
    std::vector<Pose> scaled_poses;     // the SfM poses with the recovered scale applied
    PointCloud scan;
    GaussianCloud source;               // the reconstruction with the recovered scale applied
    Transform true_transform;           // the scaled source into the scan's frame, for diagnostics
    double recovered_scale = 0.0, true_scale = 0.0;
    double prepare_seconds = 0.0;
};

struct ControlledResult {
    ControlledCase input;
    bool success = false;
    bool valid = false;                 // the pipeline's own verdict
    double translation_error_m = 0.0;   // mean over the camera poses
    double rotation_error_deg = 0.0;
    double registration_error_m = 0.0;  // RMS of |T x - T_true x| over the camera centres: registration alone
    double recovered_scale = 0.0, true_scale = 0.0;
    double tau_used = 0.0;              // the anisotropy threshold applied (1 when off)
    double retention = 0.0;             // share of the source kept by the filters
    double registration_seconds = 0.0;
    std::size_t scan_points = 0;
};

// The paper's success criterion.
constexpr double kSuccessTranslationM = 0.05;
constexpr double kSuccessRotationDeg = 5.0;

// The methods of the paper's table.
std::vector<std::string> controlledMethods();  // icp, gicp, vgicp, tls+vgicp, turbo+vgicp, ransac+vgicp, fgr+vgicp

PreparedControlledScene prepareControlledScene(const ControlledSceneParams& params);
// Whether two runs share one prepared scene (room, seed, profile, reconstruction size, walk).
bool sameScene(const ControlledSceneParams& a, const ControlledSceneParams& b);
ControlledResult runControlled(const PreparedControlledScene& scene, const ControlledRunParams& run);
ControlledResult runControlledCase(const ControlledCase& c);  // prepare + run

nlohmann::json toJson(const ControlledCase& c);    // a run's description (a plan's cell)
nlohmann::json toJson(const ControlledResult& r);  // the description and what the run gave
ControlledCase controlledCaseFromJson(const nlohmann::json& j);      // the inverse, to re-run a cell alone
ControlledResult controlledResultFromJson(const nlohmann::json& j);  // toJson's inverse (a finished cell); throws ParameterError

}  // namespace mrc::eval
