// Scale-aware registration (auto_scale.h): what the measurement reads, what auto chooses, and
// registrations with no flags across scales and kinds of data.
#include "mrc/document/registration_document.h"
#include "mrc/io/load.h"
#include "mrc/registration/auto_scale.h"
#include "mrc/registration/pipeline.h"
#include "mrc/registration/pipeline_parameters.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/sim/procedural_scene.h"
#include "mrc/sim/scan_pairs.h"
#include "mrc/util/random.h"
#include "test_helpers.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <sstream>

using namespace mrc;
using namespace mrc::registration;

namespace {

// A w × h grid on the plane y = 0 with `step` spacing, jittered a little.
PointCloud planeGrid(int w, int h, double step, std::uint64_t seed = 3) {
    PointCloud cloud;
    Random random(seed);
    for (int i = 0; i < w; ++i)
        for (int j = 0; j < h; ++j)
            cloud.addPoint(Eigen::Vector3f(float(i * step + random.uniform(-0.05, 0.05) * step), 0.0f,
                                           float(j * step + random.uniform(-0.05, 0.05) * step)));
    return cloud;
}

std::string describe(const RegistrationResult& r, const Transform& truth) {
    std::ostringstream text;
    text << "rotation error " << r.transform.rotationErrorDegrees(truth) << " deg, translation error "
         << r.transform.translationErrorMetres(truth) << " m, fitness " << r.fitness << "; " << r.scale.explanation;
    for (const auto& reason : r.validity.reasons) text << "; " << reason;
    return text.str();
}

}  // namespace

TEST(AutoScale, MeasuresSpacingExactlyAndByExtrapolation) {
    // 100 × 100 = 10 000 points: exact; 400 × 400 = 160 000: from two subsets.
    for (const auto& [side, step] : {std::pair{100, 0.01}, std::pair{400, 0.01}, std::pair{400, 0.3}}) {
        const CloudScale scale = measureCloudScale(planeGrid(side, side, step).positions);
        EXPECT_EQ(scale.points, std::size_t(side * side));
        EXPECT_NEAR(scale.spacing_m, step, 0.12 * step) << side << " points a side";
        // A square has no preferred axis in its plane: its largest extent lies between side and diagonal.
        EXPECT_GT(scale.extents_m.x(), 0.93 * side * step);
        EXPECT_LT(scale.extents_m.x(), 1.42 * side * step);
        EXPECT_LT(scale.noise_m, 0.01 * step);
        EXPECT_LT(scale.thicknessMetres(), 1e-6);  // a plane has no thickness
    }
    // Duplicated points (a file that repeats each point) do not read as zero spacing.
    PointCloud doubled = planeGrid(50, 50, 0.02);
    doubled.positions.insert(doubled.positions.end(), doubled.positions.begin(), doubled.positions.end());
    EXPECT_NEAR(measureCloudScale(doubled.positions).spacing_m, 0.02, 0.003);
    EXPECT_EQ(measureCloudScale(PointCloud{}.positions).spacing_m, 0.0);
}

TEST(AutoScale, ThePapersRoomGetsThePapersValues) {
    // The paper's setting: a furnished room scanned by a simulated Quest 3.
    const auto scene = sample::generateSampleScene({});
    ScaleChoice choice;
    const PipelineParams used = resolveScale(preset("auto"), scene.reconstruction.means, scene.scan.positions, choice);
    EXPECT_EQ(choice.mode, "auto");
    EXPECT_EQ(choice.factor, 1.0) << choice.explanation;
    EXPECT_EQ(choice.voxel_factor, 1.0) << choice.explanation;
    const plugin::ParameterValues paper = pipelineParameterValues(preset("paper-realworld"));
    const plugin::ParameterValues got = pipelineParameterValues(used);
    for (const auto& [name, value] : paper.all()) EXPECT_EQ(got.all().at(name), value) << name;
    EXPECT_NE(choice.explanation.text().find("voxel 0.1 m"), std::string::npos) << choice.explanation;
    // A real indoor scan, the small_gicp pair (3 m high, 1 cm apart): the paper's scale too.
    MRC_REQUIRE_SHARED_DATA("registration/smallgicp-source.ply");
    const auto source = io::load(test::sharedData("registration/smallgicp-source.ply"));
    const auto target = io::load(test::sharedData("registration/smallgicp-target.ply"));
    resolveScale(preset("auto"), std::get<PointCloud>(source.data).positions, std::get<PointCloud>(target.data).positions, choice);
    EXPECT_EQ(choice.factor, 1.0) << choice.explanation;
}

TEST(AutoScale, AVoxelAloneScalesTheRestAndExplicitValuesWin) {
    PipelineParams asked = preset("auto");
    asked.features.voxel_m = 0.05;
    asked.scale.pinned = {"features.voxel_m"};
    ScaleChoice choice;
    const PointCloud any = planeGrid(10, 10, 0.1);
    PipelineParams used = resolveScale(asked, any.positions, any.positions, choice);
    EXPECT_EQ(choice.mode, "voxel");
    EXPECT_DOUBLE_EQ(choice.factor, 0.5);
    EXPECT_DOUBLE_EQ(used.features.voxel_m, 0.05);
    EXPECT_DOUBLE_EQ(used.features.normal_radius_m, 0.2);
    EXPECT_DOUBLE_EQ(used.features.fpfh_radius_m, 0.4);
    EXPECT_DOUBLE_EQ(used.tls.noise_bound_m, 0.05);
    EXPECT_DOUBLE_EQ(used.fine_voxel_m, 0.04);
    EXPECT_DOUBLE_EQ(used.fine.max_correspondence_m, 0.1);
    EXPECT_DOUBLE_EQ(used.fine.voxel_resolution_m, 0.15);
    EXPECT_DOUBLE_EQ(used.source.density_cell_m, 0.1);
    EXPECT_DOUBLE_EQ(used.target.density_cell_m, 0.1);
    EXPECT_DOUBLE_EQ(used.fitness_distance_m, 0.025);
    EXPECT_DOUBLE_EQ(used.source.crop_radius_m, 10.0) << "the crop never shrinks";
    // A pinned radius keeps its value; the others still scale.
    asked.features.fpfh_radius_m = 0.3;
    asked.scale.pinned.push_back("features.fpfh_radius_m");
    used = resolveScale(asked, any.positions, any.positions, choice);
    EXPECT_DOUBLE_EQ(used.features.fpfh_radius_m, 0.3);
    EXPECT_DOUBLE_EQ(used.features.normal_radius_m, 0.2);
    // The paper's preset is fixed: nothing is measured or scaled.
    used = resolveScale(preset("paper-realworld"), any.positions, any.positions, choice);
    EXPECT_EQ(choice.mode, "fixed");
    EXPECT_FALSE(choice.measured);
    EXPECT_DOUBLE_EQ(used.features.fpfh_radius_m, 0.8);
}

TEST(AutoScale, SparsePointsKeepASmallVoxelAndGrowTheRadii) {
    // Points 0.3 m apart on a 3 m thick box: the voxel stays (downsampling would merge them), the
    // radii and distances reach their neighbours.
    PointCloud cloud = planeGrid(40, 40, 0.3);
    for (std::size_t i = 0; i < cloud.size(); i += 2) cloud.position(i).y() = float(3.0 * (i % 7) / 6.0);
    ScaleChoice choice;
    const PipelineParams used = resolveScale(preset("auto"), cloud.positions, cloud.positions, choice);
    EXPECT_EQ(choice.bound_by, "spacing") << choice.explanation;
    EXPECT_LE(used.features.voxel_m, 0.2) << choice.explanation;
    EXPECT_GE(used.features.fpfh_radius_m, 4.0) << choice.explanation;
    EXPECT_GE(used.fitness_distance_m, 0.2) << choice.explanation;
}

TEST(AutoScale, TheDocumentRoundTripsEveryChosenValue) {
    sample::SampleSceneParams small;
    small.scan_points = 20000;
    small.splats = 15000;
    const auto scene = sample::generateSampleScene(small);
    PipelineParams asked = preset("auto");
    asked.features.voxel_m = 0.2;  // --voxel 0.2 alone
    asked.scale.pinned = {"features.voxel_m"};
    const RegistrationResult result = registerAssets(scene.reconstruction, scene.scan, asked);
    ASSERT_TRUE(result.parameters_used.has_value());
    const nlohmann::json doc = document::anchoredDocument(result, asked, {}, nullptr, nullptr);
    EXPECT_EQ(doc["scale"]["mode"], "voxel");
    EXPECT_DOUBLE_EQ(doc["parameter_values"]["features.fpfh_radius_m"].get<double>(), 1.6);
    const PipelineParams back = document::paramsFromDocument(doc);
    EXPECT_FALSE(back.scale.automatic) << "read back, the values run as they are";
    const auto a = pipelineParameterValues(*result.parameters_used).all(), b = pipelineParameterValues(back).all();
    for (const auto& [name, value] : a) EXPECT_EQ(b.at(name), value) << name;
    const RegistrationResult read = document::resultFromDocument(doc);
    EXPECT_EQ(read.scale.mode, "voxel");
    EXPECT_DOUBLE_EQ(read.scale.factor, 2.0);
    // Auto's measurement goes into the document and comes back.
    const RegistrationResult automatic = registerAssets(scene.reconstruction, scene.scan, preset("auto"));
    const RegistrationResult again = document::resultFromDocument(toJson(automatic, preset("auto")));
    EXPECT_TRUE(again.scale.measured);
    EXPECT_NEAR(again.scale.target.spacing_m, automatic.scale.target.spacing_m, 1e-12);
    EXPECT_EQ(again.scale.explanation, automatic.scale.explanation);
}

// Synthetic fragments and LiDAR-like sweeps of procedural rooms, from a tabletop model (× 0.25)
// to a 100 m hall (× 20), registered with no flags.
TEST(AutoScale, SyntheticFragmentsAndSweepsAtEveryScaleRegisterWithoutFlags) {
    const TriangleMesh room = sim::proceduralScene("lab", 3);
    for (const double scale : {0.25, 1.0, 4.0, 20.0}) {
        for (const bool lidar : {false, true}) {
            const sim::ScanPair pair = lidar ? sim::lidarPair(room, scale, 11) : sim::fragmentPair(room, scale, 11);
            const RegistrationResult r = registerAssets(pair.source, pair.target, preset("auto"));
            SCOPED_TRACE(std::string(lidar ? "LiDAR" : "fragment") + " × " + std::to_string(scale) + ": " +
                         describe(r, pair.source_to_target));
            EXPECT_TRUE(r.validity.valid);
            EXPECT_LT(r.transform.rotationErrorDegrees(pair.source_to_target), 2.0);
            EXPECT_LT(r.transform.translationErrorMetres(pair.source_to_target), 0.05 * std::max(1.0, scale));
        }
    }
}

TEST(AutoScale, RetriesRecordEveryAttemptAndKeepTheBestValid) {
    MRC_REQUIRE_SHARED_DATA("registration/pcl-office1_keypoints.pcd");
    // PCL's office keypoints with mutual matching forced (no fallback, no second pass): the first attempt fails.
    const auto source = io::load(test::sharedData("registration/pcl-office1_keypoints.pcd"));
    const auto target = io::load(test::sharedData("registration/pcl-office2_keypoints.pcd"));
    const Transform truth = document::readTransformFile(test::sharedData("registration/pcl-office1_to_office2.txt"));
    PipelineParams params = preset("auto");
    params.features.match.min_mutual_matches = 0;
    // The coarse stage's second pass on every forward match finds the office by itself ...
    const RegistrationResult rescued = registerAssets(source.data, std::get<PointCloud>(target.data), params);
    EXPECT_TRUE(rescued.validity.valid) << describe(rescued, truth);
    EXPECT_TRUE(rescued.matching.one_way_after_small_clique);
    EXPECT_LT(rescued.transform.rotationErrorDegrees(truth), 5.0);
    EXPECT_LT(rescued.transform.translationErrorMetres(truth), 0.2);
    // ... so it is turned off here too, for a first attempt that fails.
    params.features.match.one_way_when_unreliable = false;
    const RegistrationResult once = registerAssets(source.data, std::get<PointCloud>(target.data), params);
    ASSERT_FALSE(once.validity.valid);
    EXPECT_TRUE(once.attempts.empty());
    EXPECT_EQ(once.validity.reasons.back().text().rfind("try: ", 0), 0u) << once.validity.reasons.back();
    params.retry.enabled = true;
    const RegistrationResult retried = registerAssets(source.data, std::get<PointCloud>(target.data), params);
    SCOPED_TRACE(describe(retried, truth));
    ASSERT_EQ(retried.attempts.size(), 4u);
    EXPECT_EQ(retried.attempts[0].change.text(), "as asked");
    EXPECT_EQ(retried.attempts[0].status, "invalid");
    EXPECT_EQ(retried.attempts[1].change.text(), "twice the scale (voxel 0.2 m)");
    EXPECT_EQ(retried.attempts[2].change.text(), "half the scale (voxel 0.05 m)");
    EXPECT_EQ(retried.attempts[3].change.text(), "coarse stage ransac");
    ASSERT_TRUE(retried.validity.valid);
    const auto& chosen = retried.attempts[std::size_t(retried.chosen_attempt)];
    EXPECT_EQ(chosen.status, "valid");
    for (const auto& a : retried.attempts) {
        if (a.status == "valid") {
            EXPECT_LE(a.fitness, chosen.fitness);
        }
    }
    EXPECT_LT(retried.transform.rotationErrorDegrees(truth), 5.0);
    EXPECT_LT(retried.transform.translationErrorMetres(truth), 0.2);
    // Recorded in the document and read back.
    const RegistrationResult back = document::resultFromDocument(toJson(retried, params));
    ASSERT_EQ(back.attempts.size(), 4u);
    EXPECT_EQ(back.chosen_attempt, retried.chosen_attempt);
    EXPECT_EQ(back.attempts[3].change.text(), "coarse stage ransac");
    // Unrelated clouds stay invalid through every attempt, and say so.
    const auto room = sample::generateSampleScene({});
    const RegistrationResult unrelated = registerAssets(room.reconstruction, std::get<PointCloud>(target.data), params);
    EXPECT_FALSE(unrelated.validity.valid);
    EXPECT_EQ(unrelated.attempts.size(), 4u);
    EXPECT_NE(unrelated.validity.reasons.back().text().find("4 attempts, none valid"), std::string::npos) << unrelated.validity.reasons.back();
}

// The shared real pairs with no flags, within the 5 cm / 2°: small_gicp's indoor pair, and
// PCL's office keypoints (0.3 m apart, no point with a twin), for which auto grows the radii and
// runs GICP (VGICP ended 3.6° / 12 cm off).
TEST(AutoScale, SharedRealPairsRegisterWithoutFlags) {
    MRC_REQUIRE_SHARED_DATA("registration/pcl-office1_keypoints.pcd");
    struct Pair {
        const char *source, *target, *truth;
        double max_rotation_deg, max_translation_m;
    };
    for (const Pair& pair : {Pair{"registration/pcl-office1_keypoints.pcd", "registration/pcl-office2_keypoints.pcd",
                                  "registration/pcl-office1_to_office2.txt", 2.0, 0.05},
                             Pair{"registration/smallgicp-source.ply", "registration/smallgicp-target.ply",
                                  "registration/smallgicp-T_target_source.txt", 2.0, 0.05}}) {
        const auto source = io::load(test::sharedData(pair.source));
        const auto target = io::load(test::sharedData(pair.target));
        const Transform truth = document::readTransformFile(test::sharedData(pair.truth));
        const RegistrationResult r = registerAssets(source.data, std::get<PointCloud>(target.data), preset("auto"));
        SCOPED_TRACE(std::string(pair.source) + ": " + describe(r, truth));
        EXPECT_TRUE(r.validity.valid);
        EXPECT_LT(r.transform.rotationErrorDegrees(truth), pair.max_rotation_deg);
        EXPECT_LT(r.transform.translationErrorMetres(truth), pair.max_translation_m);
    }
}

// The sample room with the default preset, and an unrelated pair under auto (which scales to the
// LiDAR-like outdoor scan's size): right, and still invalid.
TEST(AutoScale, TheSampleRoomRegistersAndUnrelatedCloudsStayInvalid) {
    const auto scene = sample::generateSampleScene({});
    const RegistrationResult room = registerAssets(scene.reconstruction, scene.scan, PipelineParams{});
    EXPECT_TRUE(room.validity.valid) << describe(room, scene.reconstruction_to_scan);
    EXPECT_LT(room.transform.rotationErrorDegrees(scene.reconstruction_to_scan), 0.2);
    EXPECT_LT(room.transform.translationErrorMetres(scene.reconstruction_to_scan), 0.005);
    EXPECT_EQ(room.scale.mode, "auto");
    MRC_REQUIRE_SHARED_DATA("registration/smallgicp-target.ply");
    const auto other = io::load(test::sharedData("registration/smallgicp-target.ply"));
    PipelineParams retrying;
    retrying.retry.enabled = true;
    for (const PipelineParams& params : {PipelineParams{}, retrying}) {
        const RegistrationResult unrelated = registerAssets(scene.reconstruction, std::get<PointCloud>(other.data), params);
        EXPECT_FALSE(unrelated.validity.valid) << unrelated.scale.explanation;
    }
    const sim::ScanPair lidar = sim::lidarPair(sim::proceduralScene("hall", 2), 4.0, 5);
    EXPECT_FALSE(registerAssets(scene.reconstruction, lidar.target, retrying).validity.valid);
}
