#include "mrc/eval/controlled.h"

#include "mrc/eval/trajectory.h"
#include "mrc/model/apply_transform.h"
#include "mrc/sim/depth_scanner.h"
#include "mrc/sim/procedural_scene.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

namespace mrc::eval {

std::vector<std::string> controlledMethods() {
    return {"icp", "gicp", "vgicp", "tls+vgicp", "turbo+vgicp", "ransac+vgicp", "fgr+vgicp"};
}

ControlledResult runControlledCase(const ControlledCase& c) {
    ControlledResult result;
    result.input = c;
    const TriangleMesh scene = sim::proceduralScene(c.scene, c.seed);
    Eigen::AlignedBox3d bounds;
    for (std::size_t i = 0; i < scene.vertexCount(); ++i) bounds.extend(scene.vertex(i).cast<double>());
    const std::vector<Pose> truth = sim::roomWalk(bounds, 1.6, c.walk_seconds, sim::DepthScannerParams{}.scan_interval_s);
    sim::DepthScannerParams scanner_params;
    scanner_params.seed = c.seed;
    const PointCloud scan = sim::DepthScanner(scene).scan(truth, scanner_params);
    result.scan_points = scan.size();

    sim::SyntheticReconstructionParams recon_params;
    recon_params.splats = c.splats;
    recon_params.seed = c.seed;
    sim::SyntheticReconstruction recon = sim::synthesizeSplats(scene, truth, c.profile, recon_params);
    result.true_scale = 1.0 / recon.world_to_sfm.scale();

    // Scale from the trajectories (as evo does), applied to the reconstruction and its poses.
    Trajectory reference, estimate;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        reference.push_back({static_cast<double>(i), truth[i]});
        estimate.push_back({static_cast<double>(i), recon.estimated_poses[i]});
    }
    const double scale = alignTrajectories(reference, estimate, true).estimate_to_reference.scale();
    result.recovered_scale = scale;
    const Transform scaling = Transform::fromQuaternionTranslation(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), scale);
    applyTransform(recon.splats, scaling);
    std::vector<Pose> scaled_poses;
    for (const Pose& p : recon.estimated_poses) {
        const Transform s = scaling * p;  // position scaled, orientation kept
        scaled_poses.push_back(Transform::fromQuaternionTranslation(s.rotation(), s.translation()));
    }

    registration::PipelineParams params = registration::preset("paper-replica");
    params.source.enabled = c.filters || c.tau >= 0;
    if (!c.filters) {
        params.source.crop_radius_m = 1e6;
        params.source.density_min_points = 1;
    }
    params.source.tau = c.tau;
    const auto plus = c.method.find('+');
    if (plus == std::string::npos) {
        params.coarse = registration::CoarseMethod::None;
        params.fine.method = registration::fineMethodFromString(c.method);
    } else {
        params.coarse = registration::coarseMethodFromString(c.method.substr(0, plus));
        params.fine.method = registration::fineMethodFromString(c.method.substr(plus + 1));
    }
    const registration::RegistrationResult registered = registration::registerAssets(recon.splats, scan, params);
    result.valid = registered.validity.valid;
    result.registration_seconds = registered.total_seconds;
    result.retention = registered.source_points
                           ? static_cast<double>(registered.source_after_filters) / static_cast<double>(registered.source_points)
                           : 0.0;
    double t_sum = 0.0, r_sum = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        const PoseError e = poseError(registered.transform * scaled_poses[i], truth[i]);
        t_sum += e.translation_m;
        r_sum += e.rotation_deg;
    }
    result.translation_error_m = t_sum / static_cast<double>(truth.size());
    result.rotation_error_deg = r_sum / static_cast<double>(truth.size());
    result.success = result.translation_error_m <= 0.05 && result.rotation_error_deg <= 5.0;
    return result;
}

nlohmann::json toJson(const ControlledResult& r) {
    return {{"scene", r.input.scene},
            {"seed", r.input.seed},
            {"profile", sim::toString(r.input.profile)},
            {"method", r.input.method},
            {"filters", r.input.filters},
            {"tau", r.input.tau < 0 ? nlohmann::json("auto") : nlohmann::json(r.input.tau)},
            {"splats", r.input.splats},
            {"walk_seconds", r.input.walk_seconds},
            {"success", r.success},
            {"valid", r.valid},
            {"translation_error_m", r.translation_error_m},
            {"rotation_error_deg", r.rotation_error_deg},
            {"recovered_scale", r.recovered_scale},
            {"true_scale", r.true_scale},
            {"retention", r.retention},
            {"registration_seconds", r.registration_seconds},
            {"scan_points", r.scan_points}};
}

}  // namespace mrc::eval
