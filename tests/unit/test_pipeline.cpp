#include "mrc/filters/filters.h"
#include "mrc/io/load.h"
#include "mrc/model/apply_transform.h"
#include "mrc/registration/pipeline.h"
#include "mrc/registration/pipeline_parameters.h"
#include "mrc/registration/residuals.h"
#include "mrc/document/registration_document.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"
#include "test_helpers.h"
#include "../common/shared_pair_settings.h"

#include <nlohmann/json.hpp>

#include <fstream>

using namespace mrc;
using namespace mrc::registration;
using namespace mrc::document;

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
    EXPECT_GT(json["fine_timings_s"]["preparation"].get<double>(), 0.0);
    EXPECT_GT(json["fine_timings_s"]["iterations"].get<double>(), 0.0);
    EXPECT_LT(json["fine_timings_s"]["preparation"].get<double>() + json["fine_timings_s"]["iterations"].get<double>(),
              json["timings_s"]["fine"].get<double>());
    const auto rows = json["transform"]["matrix_row_major"];
    EXPECT_EQ(rows.size(), 4u);
}

// A room mesh of a few large triangles: registered as samples of its surface by default, not as
// its handful of vertices (which carry no surface to match).
TEST(Pipeline, AMeshSourceIsSampledOnItsSurface) {
    TriangleMesh room;
    room.vertices = {0, 0, 0, 5, 0, 0, 5, 0, 4, 0, 0, 4,  // floor
                     0, 2.5f, 0, 5, 2.5f, 0, 0, 2.5f, 4};  // two walls
    room.faces = {0, 1, 2, 0, 2, 3, 0, 4, 5, 0, 5, 1, 0, 3, 6, 0, 6, 4};
    const PointCloud scan = filters::sampleMeshSurface(room, 20000, 7);
    PipelineParams params = preset("paper-realworld");
    const RegistrationResult sampled = registerAssets(room, scan, params);
    EXPECT_EQ(sampled.source_points, params.source.mesh_surface_samples);
    EXPECT_EQ(params.source.mesh_surface_samples, 200000u);
    params.source.mesh_surface_samples = 0;  // the vertices, as before
    const RegistrationResult vertices = registerAssets(room, scan, params);
    EXPECT_EQ(vertices.source_points, room.vertexCount());
    EXPECT_FALSE(vertices.validity.valid) << "seven vertices cannot be registered";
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
    const Transform reference = readTransformFile(test::sharedData("registration/smallgicp-T_target_source.txt"));
    const RegistrationResult result = registerAssets(source.data, std::get<PointCloud>(target.data), preset("paper-realworld"));
    EXPECT_TRUE(result.validity.valid);
    // small_gicp's own tests accept 2.5 deg / 0.2 m against this reference.
    EXPECT_LT(result.transform.rotationErrorDegrees(reference), 0.5);
    EXPECT_LT(result.transform.translationErrorMetres(reference), 0.05);
}

TEST(Pipeline, PclOfficeKeypointPairAgainstItsGroundTruth) {
    MRC_REQUIRE_SHARED_DATA("registration/pcl-office1_keypoints.pcd");
    const auto source = io::load(test::sharedData("registration/pcl-office1_keypoints.pcd"));
    const auto target = io::load(test::sharedData("registration/pcl-office2_keypoints.pcd"));
    const Transform truth = readTransformFile(test::sharedData("registration/pcl-office1_to_office2.txt"));
    const PipelineParams params = test::officeKeypointParams();  // radii scaled to the keypoints' spacing
    const RegistrationResult result = registerAssets(source.data, std::get<PointCloud>(target.data), params);
    EXPECT_TRUE(result.validity.valid);
    // PCL's test accepts 10° / 1 m for its K-FPCS result on this pair.
    EXPECT_LT(result.transform.rotationErrorDegrees(truth), 1.0);
    EXPECT_LT(result.transform.translationErrorMetres(truth), 0.1);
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

TEST(Pipeline, ParametersByNameRoundTripAndValidate) {
    const auto specs = pipelineParameterSpecs();
    EXPECT_GT(specs.size(), 30u);
    for (const auto& spec : specs) EXPECT_FALSE(spec.description.empty()) << spec.name;
    // Defaults are PipelineParams' own.
    const PipelineParams defaults;
    const auto values = pipelineParameterValues(defaults);
    for (const auto& spec : specs) EXPECT_EQ(values.all().at(spec.name), spec.default_value) << spec.name;
    PipelineParams p = preset("robust");
    plugin::ParameterValues changes;
    changes.set("tls.noise_bound_m", 0.07);
    changes.set("features.max_correspondences", std::int64_t(1234));
    changes.set("target.density", false);
    changes.set("features.ratio", 0.9);
    applyPipelineParameters(p, changes);
    EXPECT_DOUBLE_EQ(p.tls.noise_bound_m, 0.07);
    EXPECT_EQ(p.features.match.max_correspondences, 1234u);
    EXPECT_FALSE(p.target.density);
    EXPECT_FLOAT_EQ(p.features.match.ratio, 0.9f);
    EXPECT_EQ(p.ransac.iterations, 100000);  // untouched: the preset's
    PipelineParams copy;
    applyPipelineParameters(copy, pipelineParameterValues(p));
    EXPECT_EQ(toJson(copy).dump(), toJson(p).dump());
    plugin::ParameterValues bad;
    bad.set("tls.noise_bound_m", -1.0);
    EXPECT_THROW(applyPipelineParameters(p, bad), ParameterError);
    plugin::ParameterValues unknown;
    unknown.set("tls.magic", 1.0);
    EXPECT_THROW(applyPipelineParameters(p, unknown), ParameterError);
    plugin::ParameterValues wrong_type;
    wrong_type.set("fine.max_iterations", 2.5);
    EXPECT_THROW(applyPipelineParameters(p, wrong_type), ParameterError);
}

TEST(Residuals, NearestPointAndLocalPlaneOnAnOffsetPlane) {
    PointCloud target;  // z = 0 on a 5 cm grid
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) target.addPoint({0.05f * i, 0.05f * j, 0.0f});
    FloatArray source;
    for (int i = 5; i < 35; ++i)
        for (int j = 5; j < 35; ++j)
            for (float v : {0.05f * i + 0.013f, 0.05f * j + 0.021f, -0.5f}) source.push_back(v);  // off the grid, 0.5 m below
    const Transform lift = Transform::fromMatrix([] {
        Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
        m(2, 3) = 0.515;  // moves the source to 15 mm above the plane
        return m;
    }(), 1e-9);
    const Residuals nearest = computeResiduals(source, lift, target);
    ResidualParams plane_params;
    plane_params.mode = ResidualMode::LocalPlane;
    const Residuals plane = computeResiduals(source, lift, target, plane_params);
    ASSERT_EQ(plane.distance_m.size(), 900u);
    for (float d : plane.distance_m) EXPECT_NEAR(d, 0.015f, 1e-4f);
    for (float d : nearest.distance_m) EXPECT_GT(d, 0.02f);  // the grid spacing adds to it
    EXPECT_DOUBLE_EQ(plane.within_1cm, 0.0);
    EXPECT_DOUBLE_EQ(plane.within_2cm, 1.0);
    EXPECT_NEAR(plane.median_m, 0.015, 1e-4);
    EXPECT_LT(nearest.within_2cm, 0.01);
    const auto histogram = residualHistogram(plane.distance_m, 0.05, 5);  // 1 cm bins
    EXPECT_EQ(histogram[1], 900u);
    EXPECT_THROW(computeResiduals(source, lift, PointCloud{}), ParameterError);
    EXPECT_THROW(residualHistogram(plane.distance_m, 0.0, 5), ParameterError);
}

TEST(ResultExport, AnchoredDocumentUnityConventionAndReadingBack) {
    const Transform t = Transform::fromMatrix([] {
        Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
        m.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, 1.0, -0.2).normalized()).toRotationMatrix();
        m.block<3, 1>(0, 3) = Eigen::Vector3d(0.5, -1.25, 2.0);
        return m;
    }());
    RegistrationResult result;
    result.transform = result.coarse_transform = t;
    result.validity.valid = true;
    AnchorFrame anchor;
    anchor.kind = "spatial_anchor";
    anchor.name = "living-room";
    anchor.uuid = "0f8fad5b-d9cb-469f-a165-70867728950e";
    const auto doc = anchoredDocument(result, preset("fast"), anchor, nullptr, nullptr);
    EXPECT_EQ(doc["schema"], "mrcompare.registration/1");
    EXPECT_EQ(doc["anchor"]["uuid"], anchor.uuid);
    EXPECT_EQ(doc["handedness"], "right");
    EXPECT_EQ(doc["methods"]["coarse"], "tls");
    EXPECT_DOUBLE_EQ(doc["parameter_values"]["features.voxel_m"].get<double>(), 0.15);  // the preset's
    EXPECT_EQ(anchorFromDocument(doc).name, "living-room");
    // Unity: the matrix is S M S, and its quaternion (x, y, z, w) gives the same rotation.
    const auto& u = doc["unity"];
    Eigen::Matrix4d mu;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) mu(r, c) = u["matrix_row_major"][r][c].get<double>();
    const Eigen::Matrix4d s = Eigen::Vector4d(1, 1, -1, 1).asDiagonal();
    EXPECT_LT((mu - s * t.matrix() * s).norm(), 1e-12);
    const Eigen::Quaterniond qu(u["quaternion_xyzw"][3].get<double>(), u["quaternion_xyzw"][0].get<double>(),
                                u["quaternion_xyzw"][1].get<double>(), u["quaternion_xyzw"][2].get<double>());
    EXPECT_LT((qu.toRotationMatrix() - mu.block<3, 3>(0, 0)).norm(), 1e-9);
    EXPECT_DOUBLE_EQ(u["position_m"][2].get<double>(), -2.0);
    // Reading back: the document, and the 4x4 text.
    const std::string dir = test::tempDir("result-export");
    {
        std::ofstream(dir + "/result.json") << doc.dump(2);
        std::ofstream(dir + "/matrix.txt") << matrixText(t, "source to scan");
    }
    EXPECT_LT((readTransformFile(dir + "/result.json").matrix() - t.matrix()).norm(), 1e-9);
    EXPECT_LT((readTransformFile(dir + "/matrix.txt").matrix() - t.matrix()).norm(), 1e-12);
    std::ofstream(dir + "/short.txt") << "1 0 0 0\n0 1 0\n";
    try {
        readTransformFile(dir + "/short.txt");
        FAIL() << "a short matrix was read";
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("short.txt"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
    // The document reads back into a result and the parameters that made it.
    RegistrationResult full = result;
    full.fitness = 0.8;
    full.fine_history.push_back({1.5, 120, 0.01});
    full.fine_preparation_seconds = 0.25;
    full.fine_iteration_seconds = 0.125;
    full.validity.reasons.push_back(Message("a doubt"));
    full.validity.reasons.push_back(sentence("Verdict", "fine: %1").with(sentence("Verdict", "did not converge in %1 iterations").with(30)));
    PipelineParams made = preset("robust");
    made.coarse = CoarseMethod::Fgr;
    made.fine.method = FineMethod::Gicp;
    made.source.box_m = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -2, -3), Eigen::Vector3d(1, 2, 3));
    const auto written = anchoredDocument(full, made, {}, nullptr, nullptr);
    const RegistrationResult back = resultFromDocument(written);
    EXPECT_LT((back.transform.matrix() - t.matrix()).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(back.fitness, 0.8);
    ASSERT_EQ(back.fine_history.size(), 1u);
    EXPECT_EQ(back.fine_history[0].inliers, 120u);
    EXPECT_DOUBLE_EQ(back.fine_preparation_seconds, 0.25);
    EXPECT_DOUBLE_EQ(back.fine_iteration_seconds, 0.125);
    EXPECT_EQ(back.validity.reasons, full.validity.reasons) << "the sentences come back as sentences, not only as English";
    // A document written before messages holds only the English: it reads back as plain text.
    nlohmann::json older = written;
    older["verdict"].erase("reason_messages");
    const RegistrationResult old_back = resultFromDocument(older);
    ASSERT_EQ(old_back.validity.reasons.size(), full.validity.reasons.size());
    EXPECT_EQ(old_back.validity.reasons.back().text(), "fine: did not converge in 30 iterations");
    EXPECT_TRUE(old_back.validity.reasons.back().context().empty());
    const PipelineParams params_back = paramsFromDocument(written);
    EXPECT_FALSE(params_back.scale.automatic) << "a document's values are the ones run, not scaled again";
    made.scale.automatic = false;
    EXPECT_EQ(toJson(params_back).dump(), toJson(made).dump());
    nlohmann::json broken = written;
    broken["transform"].erase("matrix_row_major");
    broken["transform"].erase("quaternion_wxyz");
    EXPECT_THROW(resultFromDocument(broken), ParameterError);
    EXPECT_THROW(resultFromDocument(nlohmann::json{{"schema", "other/1"}}), ParameterError);
    anchor.uuid = "not-a-uuid";
    EXPECT_THROW(anchoredDocument(result, PipelineParams{}, anchor, nullptr, nullptr), ParameterError);
}

TEST(Pipeline, CropCentreAndBoxSelectTheSource) {
    sample::SampleSceneParams params;
    const auto scene = sample::generateSampleScene(params);
    PipelineParams p = preset("paper-realworld");
    p.source.box_m = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(1e3), Eigen::Vector3d::Constant(1e3 + 1));  // far from everything
    const RegistrationResult nothing = registerAssets(scene.reconstruction, scene.scan, p);
    EXPECT_FALSE(nothing.validity.valid);
    EXPECT_EQ(nothing.source_after_filters, 0u);
    p.source.box_m.reset();
    p.source.crop_centre_m = Eigen::Vector3d::Constant(1e3);
    EXPECT_EQ(registerAssets(scene.reconstruction, scene.scan, p).source_after_filters, 0u);
    p.source.crop_centre_m.setZero();
    const RegistrationResult all = registerAssets(scene.reconstruction, scene.scan, p);
    EXPECT_TRUE(all.validity.valid);
    EXPECT_EQ(all.coarse_correspondences.size(), all.correspondences);
    EXPECT_EQ(all.coarse_inlier_indices.size(), all.coarse_inliers);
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
    EXPECT_EQ(stages, (std::vector<std::string>{"scale", "filter", "downsample", "features", "match", "coarse", "fine", "verdict"}));
    EXPECT_TRUE(full.validity.valid);
    const RegistrationResult cancelled = registerAssets(scene.reconstruction, scene.scan, {}, {},
                                                        [](const std::string& stage, double) { return stage != "match"; });
    EXPECT_FALSE(cancelled.validity.valid);
    ASSERT_FALSE(cancelled.validity.reasons.empty());
    EXPECT_EQ(cancelled.validity.reasons.back().text(), "cancelled");
}

// Point-to-plane ICP through the pipeline: the target's normals are estimated for the fine stage
// (it used to throw "point-to-plane ICP needs target normals" whatever the scan held).
TEST(Pipeline, PointToPlaneIcpRunsThroughThePipeline) {
    sample::SampleSceneParams scene_params;
    scene_params.scan_points = 60000;
    scene_params.splats = 40000;
    const auto scene = sample::generateSampleScene(scene_params);
    PipelineParams params = preset("paper-realworld");
    params.fine.method = FineMethod::IcpPointToPlane;
    const RegistrationResult result = registerAssets(scene.reconstruction, scene.scan, params);
    EXPECT_TRUE(result.validity.valid);
    EXPECT_LT(result.transform.rotationErrorDegrees(scene.reconstruction_to_scan), 0.2);
    EXPECT_LT(result.transform.translationErrorMetres(scene.reconstruction_to_scan), 0.005);
    EXPECT_FALSE(result.fine_history.empty());
}

TEST(Pipeline, PointToPlaneIcpOnTheRedwoodScan) {
    MRC_REQUIRE_SHARED_DATA("scans/open3d-redwood-livingroom-fragment.pcd");
    const auto loaded = io::load(test::sharedData("scans/open3d-redwood-livingroom-fragment.pcd"));
    const PointCloud& scan = std::get<PointCloud>(loaded.data);
    ASSERT_TRUE(scan.hasNormals());
    // The scan against itself moved by 3 cm / 1°, from identity: fine stage only.
    const Transform truth = Transform::fromQuaternionTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 180.0, Eigen::Vector3d(0.3, 1.0, 0.2).normalized())),
        Eigen::Vector3d(0.03, -0.02, 0.01));
    PointCloud moved = scan;
    applyTransform(moved, truth);
    PipelineParams params = preset("paper-realworld");
    params.coarse = CoarseMethod::None;
    params.fine.method = FineMethod::IcpPointToPlane;
    params.fine_voxel_m = 0.02;
    const RegistrationResult result = registerAssets(scan, moved, params);
    EXPECT_LT(result.transform.rotationErrorDegrees(truth), 0.1);
    EXPECT_LT(result.transform.translationErrorMetres(truth), 0.003);
    EXPECT_TRUE(result.validity.valid) << (result.validity.reasons.empty() ? "" : result.validity.reasons.back().text());
}
