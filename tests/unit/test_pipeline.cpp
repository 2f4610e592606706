#include "mrc/io/load.h"
#include "mrc/model/apply_transform.h"
#include "mrc/registration/pipeline.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"
#include "test_helpers.h"

#include <nlohmann/json.hpp>

#include <fstream>

using namespace mrc;
using namespace mrc::registration;

namespace {

Transform readMatrixFile(const std::string& path) {
    std::ifstream in(path);
    Eigen::Matrix4d m;
    std::string line;
    int row = 0;
    while (std::getline(in, line) && row < 4) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream values(line);
        for (int c = 0; c < 4; ++c) values >> m(row, c);
        ++row;
    }
    return Transform::fromMatrix(m, 1e-4);
}

}  // namespace

TEST(Pipeline, SampleRoomWithDefaults) {
    sample::SampleSceneParams params;
    const auto scene = sample::generateSampleScene(params);
    const RegistrationResult result = registerAssets(scene.reconstruction, scene.scan, preset("paper-realworld"));
    EXPECT_TRUE(result.validity.valid);
    EXPECT_LT(result.transform.rotationErrorDegrees(scene.reconstruction_to_scan), 0.2);
    EXPECT_LT(result.transform.translationErrorMetres(scene.reconstruction_to_scan), 0.005);
    EXPECT_GT(result.fitness, 0.9);
    EXPECT_GT(result.tau_used, 0.0f);
    const auto json = toJson(result, preset("paper-realworld"));
    EXPECT_EQ(json["schema"], "mrcompare.registration/1");
    EXPECT_EQ(json["verdict"]["valid"], true);
    EXPECT_TRUE(json["timings_s"].contains("coarse"));
    const auto rows = json["transform"]["matrix_row_major"];
    EXPECT_EQ(rows.size(), 4u);
}

TEST(Pipeline, UnrelatedCloudsAreInvalid) {
    MRC_REQUIRE_SHARED_DATA("registration/smallgicp-target.ply");
    // An outdoor LiDAR scan against the sample room: nothing corresponds.
    const auto scene = sample::generateSampleScene({});
    const auto lidar = io::load(test::sharedData("registration/smallgicp-target.ply"));
    const RegistrationResult result = registerAssets(scene.reconstruction, std::get<PointCloud>(lidar.data), preset("paper-realworld"));
    EXPECT_FALSE(result.validity.valid);
    EXPECT_FALSE(result.validity.reasons.empty());
}

TEST(Pipeline, SmallGicpLidarPairAgainstItsReference) {
    MRC_REQUIRE_SHARED_DATA("registration/smallgicp-source.ply");
    const auto source = io::load(test::sharedData("registration/smallgicp-source.ply"));
    const auto target = io::load(test::sharedData("registration/smallgicp-target.ply"));
    const Transform reference = readMatrixFile(test::sharedData("registration/smallgicp-T_target_source.txt"));
    const RegistrationResult result = registerAssets(source.data, std::get<PointCloud>(target.data), preset("paper-realworld"));
    EXPECT_TRUE(result.validity.valid);
    // small_gicp's own tests accept 2.5 deg / 0.2 m against this reference.
    EXPECT_LT(result.transform.rotationErrorDegrees(reference), 0.5);
    EXPECT_LT(result.transform.translationErrorMetres(reference), 0.05);
}

TEST(Pipeline, BunnyUnderRandomMotionsWithOutliers) {
    MRC_REQUIRE_SHARED_DATA("registration/pcl-bun0.pcd");
    const auto bunny = io::load(test::sharedData("registration/pcl-bun0.pcd"));
    PipelineParams params = preset("paper-realworld");
    // The bunny is 15 cm across: the paper's room-scale radii scaled down by 20.
    params.source.enabled = false;
    params.target.density = false;
    params.features.voxel_m = 0.004;
    params.features.normal_radius_m = 0.015;
    params.features.fpfh_radius_m = 0.04;
    params.features.match.ratio = 1.0f;
    params.tls.noise_bound_m = 0.004;
    params.fine_voxel_m = 0.002;
    params.fine.voxel_resolution_m = 0.015;
    params.fine.max_correspondence_m = 0.01;
    params.fitness_distance_m = 0.003;
    Random random(21);
    int successes = 0;
    for (int trial = 0; trial < 5; ++trial) {
        const Eigen::Vector3d axis = Eigen::Vector3d(random.normal(), random.normal(), random.normal()).normalized();
        const Transform truth = Transform::fromQuaternionTranslation(
            Eigen::Quaterniond(Eigen::AngleAxisd(random.uniform(0.2, 1.0), axis)),
            Eigen::Vector3d(random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1)));
        PointCloud target = std::get<PointCloud>(bunny.data);
        target.normals.clear();
        target.scalar_fields.clear();
        applyTransform(target, truth);
        for (int k = 0; k < 60; ++k)  // 15 % outliers scattered about the bunny
            target.addPoint(truth.apply(Eigen::Vector3d(random.uniform(-0.1, 0.1), random.uniform(0.0, 0.2),
                                                        random.uniform(-0.1, 0.1)))
                                .cast<float>());
        const RegistrationResult result = registerAssets(bunny.data, target, params);
        if (result.validity.valid && result.transform.rotationErrorDegrees(truth) < 2.0 &&
            result.transform.translationErrorMetres(truth) < 0.005)
            ++successes;
    }
    EXPECT_GE(successes, 4);
}

TEST(Pipeline, PresetsAndBadParameters) {
    for (const auto& name : presetNames()) EXPECT_NO_THROW(preset(name));
    EXPECT_THROW(preset("turbo-magic"), ParameterError);
    PipelineParams params;
    params.source.crop_radius_m = -1;
    EXPECT_THROW(registerAssets(GaussianCloud{}, PointCloud{}, params), ParameterError);
    const RegistrationResult empty = registerAssets(PointCloud{}, PointCloud{}, PipelineParams{});
    EXPECT_FALSE(empty.validity.valid);
}

TEST(Pipeline, EveryCoarseAndFineCombinationOnASyntheticRoom) {
    sample::SampleSceneParams scene_params;
    scene_params.scan_points = 40000;
    scene_params.splats = 30000;
    scene_params.offset_rotation_deg = 30.0;
    scene_params.offset_translation_m = 0.5;
    const auto scene = sample::generateSampleScene(scene_params);
    for (CoarseMethod coarse : {CoarseMethod::TlsClique, CoarseMethod::TurboClique, CoarseMethod::Ransac, CoarseMethod::Fgr})
        for (FineMethod fine : {FineMethod::Vgicp, FineMethod::Gicp, FineMethod::IcpPointToPoint}) {
            PipelineParams params = preset("paper-realworld");
            params.coarse = coarse;
            params.fine.method = fine;
            const RegistrationResult result = registerAssets(scene.reconstruction, scene.scan, params);
            const std::string what = std::string(toString(coarse)) + " + " + toString(fine);
            EXPECT_TRUE(result.validity.valid) << what;
            EXPECT_LT(result.transform.rotationErrorDegrees(scene.reconstruction_to_scan), 1.0) << what;
            EXPECT_LT(result.transform.translationErrorMetres(scene.reconstruction_to_scan), 0.02) << what;
        }
}

TEST(Pipeline, ProgressReportsStagesAndCancels) {
    sample::SampleSceneParams scene_params;
    scene_params.scan_points = 20000;
    scene_params.splats = 15000;
    const auto scene = sample::generateSampleScene(scene_params);
    std::vector<std::string> stages;
    const RegistrationResult full = registerAssets(scene.reconstruction, scene.scan, {}, {}, [&](const std::string& stage, double) {
        if (stages.empty() || stages.back() != stage) stages.push_back(stage);
        return true;
    });
    EXPECT_EQ(stages, (std::vector<std::string>{"filter", "downsample", "features", "match", "coarse", "fine"}));
    EXPECT_TRUE(full.validity.valid);
    const RegistrationResult cancelled = registerAssets(scene.reconstruction, scene.scan, {}, {},
                                                        [](const std::string& stage, double) { return stage != "match"; });
    EXPECT_FALSE(cancelled.validity.valid);
    ASSERT_FALSE(cancelled.validity.reasons.empty());
    EXPECT_EQ(cancelled.validity.reasons.back(), "cancelled");
}
