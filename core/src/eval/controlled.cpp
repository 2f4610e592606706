#include "mrc/eval/controlled.h"

#include "mrc/eval/trajectory.h"
#include "mrc/io/world_import.h"
#include "mrc/model/apply_transform.h"
#include "mrc/model/scene.h"
#include "mrc/registration/pipeline.h"
#include "mrc/sim/depth_scanner.h"
#include "mrc/sim/procedural_scene.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>

namespace mrc::eval {

std::vector<std::string> controlledMethods() {
    return {"icp", "gicp", "vgicp", "tls+vgicp", "turbo+vgicp", "ransac+vgicp", "fgr+vgicp"};
}

namespace {

// Each (scene, seed) draws its own scan noise and its own unknown SfM frame: seeded by the seed
// alone, every room got the same rotation and scale, and the success table measured one draw.
std::uint64_t runSeed(const std::string& scene, std::uint64_t seed) {
    std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a over the scene's name, then the seed mixed in
    for (const unsigned char c : scene) h = (h ^ c) * 0x100000001b3ull;
    h ^= seed + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return h;
}

TriangleMesh sceneFromFile(const std::string& path) {
    io::LoadResult loaded = io::loadIntoWorld(path);
    TriangleMesh* mesh = std::get_if<TriangleMesh>(&loaded.data);
    if (!mesh)
        throw ParameterError(path + ": a benchmark scene must be a mesh (its surface is scanned), not " +
                             (std::holds_alternative<PointCloud>(loaded.data) ? "a point cloud" : "splats"));
    if (mesh->faces.empty()) throw ParameterError(path + ": the mesh has no triangles to scan");
    return std::move(*mesh);
}

}  // namespace

PreparedControlledScene prepareControlledScene(const ControlledSceneParams& params) {
    const auto start = std::chrono::steady_clock::now();
    PreparedControlledScene prepared;
    prepared.params = params;
    const TriangleMesh scene = params.scene_file.empty() ? sim::proceduralScene(params.scene, params.seed) : sceneFromFile(params.scene_file);
    const Eigen::AlignedBox3d bounds = placedBounds(scene.vertices);
    // A user's room can be much larger than the procedural ones (the habitat room: 10.5 x 10.8 m,
    // of which a 6 s walk saw too little to reconstruct): their walk goes once round its ellipse.
    const double walk_seconds =
        params.scene_file.empty() ? params.walk_seconds : std::max(params.walk_seconds, sim::roomWalkLoopSeconds(bounds));
    prepared.true_poses = sim::roomWalk(bounds, 1.6, walk_seconds, sim::DepthScannerParams{}.scan_interval_s);
    sim::DepthScannerParams scanner_params;
    scanner_params.seed = runSeed(params.scene, params.seed);
    prepared.scan = sim::DepthScanner(scene).scan(prepared.true_poses, scanner_params);

    sim::SyntheticReconstructionParams recon_params;
    recon_params.splats = params.splats;
    recon_params.seed = runSeed(params.scene, params.seed) + 1;
    sim::SyntheticReconstruction recon = sim::synthesizeSplats(scene, prepared.true_poses, params.profile, recon_params);
    prepared.true_scale = 1.0 / recon.world_to_sfm.scale();

    // Scale from the trajectories (as evo does), applied to the reconstruction and its poses.
    Trajectory reference, estimate;
    for (std::size_t i = 0; i < prepared.true_poses.size(); ++i) {
        reference.push_back({static_cast<double>(i), prepared.true_poses[i]});
        estimate.push_back({static_cast<double>(i), recon.estimated_poses[i]});
    }
    const double scale = alignTrajectories(reference, estimate, true).estimate_to_reference.scale();
    prepared.recovered_scale = scale;
    const Transform scaling = Transform::fromQuaternionTranslation(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), scale);
    applyTransform(recon.splats, scaling);
    prepared.source = std::move(recon.splats);
    prepared.true_transform = recon.world_to_sfm.inverse() * scaling.inverse();
    for (const Pose& p : recon.estimated_poses) {
        const Transform s = scaling * p;  // position scaled, orientation kept
        prepared.scaled_poses.push_back(Transform::fromQuaternionTranslation(s.rotation(), s.translation()));
    }
    prepared.prepare_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return prepared;
}

ControlledResult runControlled(const PreparedControlledScene& scene, const ControlledRunParams& run) {
    ControlledResult result;
    static_cast<ControlledSceneParams&>(result.input) = scene.params;
    static_cast<ControlledRunParams&>(result.input) = run;
    result.scan_points = scene.scan.size();
    result.true_scale = scene.true_scale;
    result.recovered_scale = scene.recovered_scale;

    registration::PipelineParams params = registration::preset("paper-replica");
    params.source.enabled = run.filters || run.tau < 1.0;  // tau < 0 (auto) prunes too
    if (!run.filters) {
        params.source.crop_radius_m = 1e6;
        params.source.density_min_points = 1;
    }
    params.source.tau = run.tau;
    params.retry.enabled = run.retry;
    const auto plus = run.method.find('+');
    if (plus == std::string::npos) {
        // A fine method alone, as the paper's table has it: without the verdict's turn search,
        // which on box rooms finds the room from wherever the fine stage left it (GICP alone
        // with it: 47 of 48 filtered runs; see docs/controlled-benchmark.md).
        params.coarse = registration::CoarseMethod::None;
        params.turns.enabled = false;
        params.fine.method = registration::fineMethodFromString(run.method);
    } else {
        params.coarse = registration::coarseMethodFromString(run.method.substr(0, plus));
        params.fine.method = registration::fineMethodFromString(run.method.substr(plus + 1));
    }
    const registration::RegistrationResult registered = registration::registerAssets(scene.source, scene.scan, params);
    result.valid = registered.validity.valid;
    result.registration_seconds = registered.total_seconds;
    result.tau_used = params.source.enabled ? registered.tau_used : 1.0;
    result.retention = registered.source_points
                           ? static_cast<double>(registered.source_after_filters) / static_cast<double>(registered.source_points)
                           : 0.0;
    double t_sum = 0.0, r_sum = 0.0, registration_sq = 0.0;
    for (std::size_t i = 0; i < scene.true_poses.size(); ++i) {
        const PoseError e = poseError(registered.transform * scene.scaled_poses[i], scene.true_poses[i]);
        t_sum += e.translation_m;
        r_sum += e.rotation_deg;
        const Eigen::Vector3d c = scene.scaled_poses[i].translation();
        registration_sq += (registered.transform.apply(c) - scene.true_transform.apply(c)).squaredNorm();
    }
    const double n = static_cast<double>(scene.true_poses.size());
    result.translation_error_m = t_sum / n;
    result.rotation_error_deg = r_sum / n;
    result.registration_error_m = std::sqrt(registration_sq / n);
    result.success = result.translation_error_m <= kSuccessTranslationM && result.rotation_error_deg <= kSuccessRotationDeg;
    return result;
}

ControlledResult runControlledCase(const ControlledCase& c) { return runControlled(prepareControlledScene(c), c); }

bool sameScene(const ControlledSceneParams& a, const ControlledSceneParams& b) {
    return a.scene == b.scene && a.scene_file == b.scene_file && a.seed == b.seed && a.profile == b.profile && a.splats == b.splats &&
           a.walk_seconds == b.walk_seconds;
}

nlohmann::json toJson(const ControlledCase& c) {
    return {{"scene", c.scene},
            {"scene_file", c.scene_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.scene_file)},
            {"seed", c.seed},
            {"profile", sim::toString(c.profile)},
            {"splats", c.splats},
            {"walk_seconds", c.walk_seconds},
            {"method", c.method},
            {"filters", c.filters},
            {"tau", c.tau < 0 ? nlohmann::json("auto") : nlohmann::json(c.tau)},
            {"retry", c.retry}};
}

nlohmann::json toJson(const ControlledResult& r) {
    nlohmann::json j = toJson(r.input);
    j.update({{"tau_used", r.tau_used},
              {"success", r.success},
              {"valid", r.valid},
              {"translation_error_m", r.translation_error_m},
              {"rotation_error_deg", r.rotation_error_deg},
              {"registration_error_m", r.registration_error_m},
              {"recovered_scale", r.recovered_scale},
              {"true_scale", r.true_scale},
              {"retention", r.retention},
              {"registration_seconds", r.registration_seconds},
              {"scan_points", r.scan_points}});
    return j;
}

ControlledCase controlledCaseFromJson(const nlohmann::json& j) {
    try {
        ControlledCase c;
        c.scene = j.at("scene").get<std::string>();
        if (j.contains("scene_file") && !j.at("scene_file").is_null()) c.scene_file = j.at("scene_file").get<std::string>();
        c.seed = j.at("seed").get<std::uint64_t>();
        c.profile = sim::splatProfileFromString(j.at("profile").get<std::string>());
        c.splats = j.at("splats").get<std::size_t>();
        c.walk_seconds = j.at("walk_seconds").get<double>();
        c.method = j.at("method").get<std::string>();
        c.filters = j.at("filters").get<bool>();
        c.tau = j.at("tau").is_string() ? -1.0 : j.at("tau").get<double>();
        c.retry = j.value("retry", false);  // cells written before retries were offered ran without
        return c;
    } catch (const nlohmann::json::exception& e) {
        throw ParameterError(std::string("controlled-benchmark run description: ") + e.what());
    }
}

ControlledResult controlledResultFromJson(const nlohmann::json& j) {
    ControlledResult r;
    r.input = controlledCaseFromJson(j);
    try {
        r.tau_used = j.at("tau_used").get<double>();
        r.success = j.at("success").get<bool>();
        r.valid = j.at("valid").get<bool>();
        r.translation_error_m = j.at("translation_error_m").get<double>();
        r.rotation_error_deg = j.at("rotation_error_deg").get<double>();
        r.registration_error_m = j.at("registration_error_m").get<double>();
        r.recovered_scale = j.at("recovered_scale").get<double>();
        r.true_scale = j.at("true_scale").get<double>();
        r.retention = j.at("retention").get<double>();
        r.registration_seconds = j.at("registration_seconds").get<double>();
        r.scan_points = j.at("scan_points").get<std::size_t>();
    } catch (const nlohmann::json::exception& e) {
        throw ParameterError(std::string("controlled-benchmark result: ") + e.what());
    }
    return r;
}

}  // namespace mrc::eval
