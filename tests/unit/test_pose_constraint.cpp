// The verdict's slide check: a registration whose inliers do not hold the pose in some direction
// reads doubtful, a correct one on a closed room does not. And its turn search: a room placed
// turned by one of its near-symmetries is turned back, a correct placement is left as it is.
#include "mrc/io/load.h"
#include "mrc/registration/pipeline.h"
#include "mrc/registration/pose_constraint.h"
#include "mrc/registration/turn_search.h"
#include "mrc/document/registration_document.h"
#include "mrc/registration/preprocess.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/util/error.h"
#include "mrc/util/random.h"
#include "test_helpers.h"

#include <nlohmann/json.hpp>

#include <cstdio>

using namespace mrc;
using namespace mrc::registration;
using namespace mrc::document;

namespace {

// Points on axis-aligned rectangles, 1 point per `spacing_m`² on average, with normal noise.
struct Rectangle {
    Eigen::Vector3d origin, u, v;
};

PointCloud samplePlanes(const std::vector<Rectangle>& planes, double spacing_m, double noise_m, std::uint64_t seed) {
    Random random(seed);
    PointCloud cloud;
    for (const Rectangle& r : planes) {
        const Eigen::Vector3d n = r.u.cross(r.v).normalized();
        const auto count = static_cast<std::size_t>(r.u.cross(r.v).norm() / (spacing_m * spacing_m));
        for (std::size_t i = 0; i < count; ++i) {
            const Eigen::Vector3d p = r.origin + random.uniform() * r.u + random.uniform() * r.v + random.normal(0, noise_m) * n;
            cloud.addPoint(p.cast<float>());
        }
    }
    return cloud;
}

// A closed box room w x d x h (y up) with a table, the shape of most of the product's scans.
std::vector<Rectangle> boxRoom(double w, double d, double h) {
    const Eigen::Vector3d X(w, 0, 0), Y(0, h, 0), Z(0, 0, d);
    std::vector<Rectangle> planes = {{{0, 0, 0}, X, Z}, {{0, h, 0}, X, Z}, {{0, 0, 0}, X, Y},
                                     {{0, 0, d}, X, Y}, {{0, 0, 0}, Z, Y}, {{w, 0, 0}, Z, Y}};
    const Eigen::Vector3d t0(0.8, 0.0, 0.9), tx(1.2, 0, 0), ty(0, 0.75, 0), tz(0, 0, 0.7);
    planes.push_back({t0 + ty, tx, tz});       // table top
    planes.push_back({t0, tx, ty});            // its sides
    planes.push_back({t0 + tz, tx, ty});
    planes.push_back({t0, tz, ty});
    planes.push_back({t0 + tx, tz, ty});
    return planes;
}

// A corridor along x without end walls: nothing holds a slide along it.
std::vector<Rectangle> corridor(double length, double width, double height) {
    const Eigen::Vector3d X(length, 0, 0), Y(0, height, 0), Z(0, 0, width);
    return {{{0, 0, 0}, X, Z}, {{0, height, 0}, X, Z}, {{0, 0, 0}, X, Y}, {{0, 0, width}, X, Y}};
}

Transform translation(const Eigen::Vector3d& t) { return Transform::fromQuaternionTranslation(Eigen::Quaterniond::Identity(), t); }

void print(const char* what, const PoseConstraint& c) {
    std::printf("%-34s held %.4f kept %.3f inliers %.3f shift %.2f m %.3f vs %.3f doubtful %d  %s\n", what, c.held_share,
                c.kept_ratio, c.inlier_share, c.best_shift_m.norm(), c.shifted_share, c.unshifted_share, c.doubtful ? 1 : 0,
                c.reason.text().c_str());
}

}  // namespace

TEST(PoseConstraint, ABoxRoomAtItsPoseIsHeldAndSlidIsDoubtful) {
    const auto planes = boxRoom(4.0, 3.2, 2.6);
    const PointCloud source = voxelDownsample(samplePlanes(planes, 0.03, 0.005, 1), 0.08f);
    const PointCloud target = voxelDownsample(samplePlanes(planes, 0.025, 0.01, 2), 0.08f);
    const PoseConstraint truth = checkPoseConstraint(source, target, Transform{}, 0.05);
    print("box room at its pose", truth);
    EXPECT_TRUE(truth.judged);
    EXPECT_FALSE(truth.doubtful) << truth.reason;
    EXPECT_GT(truth.held_share, 0.1);
    for (const double slide : {0.1, 0.2, 0.3, 0.5}) {
        for (const Eigen::Vector3d& direction : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.8, 0, 0.6)}) {
            const PoseConstraint slid = checkPoseConstraint(source, target, translation(slide * direction), 0.05);
            char what[64];
            std::snprintf(what, sizeof what, "box room slid %.1f m (%.1f,%.1f,%.1f)", slide, direction.x(), direction.y(), direction.z());
            print(what, slid);
            EXPECT_TRUE(slid.doubtful) << what;
            EXPECT_NE(slid.reason.text().find("slid"), std::string::npos) << slid.reason;
            // The direction it names is the slide's (in the floor's plane, the walls that face it off the target).
            const Eigen::Vector3d named = slid.held_share < PoseConstraintParams{}.min_held_share ? slid.weakest_direction : slid.kept_direction;
            EXPECT_LT(std::abs(named.y()), 0.3) << what;
        }
    }
}

TEST(PoseConstraint, ACorridorCannotBeToldApartFromASlidOne) {
    const auto planes = corridor(12.0, 2.0, 2.5);
    const PointCloud source = voxelDownsample(samplePlanes(planes, 0.03, 0.005, 3), 0.08f);
    const PointCloud target = voxelDownsample(samplePlanes(planes, 0.025, 0.01, 4), 0.08f);
    for (const double slide : {0.0, 0.1, 0.3, 0.5}) {
        const PoseConstraint c = checkPoseConstraint(source, target, translation({slide, 0, 0}), 0.05);
        print(slide == 0 ? "corridor at its pose" : "corridor slid along its axis", c);
        EXPECT_TRUE(c.doubtful);
        EXPECT_GT(std::abs(c.weakest_direction.x()), 0.95);  // the corridor's axis
        EXPECT_NE(c.reason.text().find("the x axis"), std::string::npos) << c.reason;
    }
}

TEST(PoseConstraint, TooFewPointsAreNotJudgedAndBadParametersAreRefused) {
    PointCloud few;
    for (int i = 0; i < 5; ++i) few.addPoint(Eigen::Vector3f(float(i), 0, 0));
    EXPECT_FALSE(checkPoseConstraint(few, few, Transform{}, 0.05).judged);
    EXPECT_FALSE(checkPoseConstraint(few, few, Transform{}, 0.05).doubtful);
    EXPECT_THROW(checkPoseConstraint(few, few, Transform{}, 0.0), ParameterError);
    PoseConstraintParams bad;
    bad.normal_neighbours = 2;
    EXPECT_THROW(checkPoseConstraint(few, few, Transform{}, 0.05, bad), ParameterError);
}

// The sample room registered by the fine stage alone from identity (the demo's files without
// --initial) slides 0.45 m along its walls and keeps 68 % of its points within 10 cm: the fitness
// check passes it, the constraint check must not.
TEST(PoseConstraint, TheSampleRoomSlidByAFineStageFromIdentityIsNotValid) {
    const auto scene = sample::generateSampleScene({});
    PipelineParams params = preset("paper-realworld");
    params.coarse = CoarseMethod::None;
    params.fine.method = FineMethod::Gicp;
    params.fine.max_correspondence_m = 0.3;
    params.fitness_distance_m = 0.1;
    params.turns.enabled = false;  // the turn search finds the room again (see below); this is the slide check's test
    const RegistrationResult result = registerAssets(scene.reconstruction, scene.scan, params);
    const double error_m = result.transform.translationErrorMetres(scene.reconstruction_to_scan);
    print("sample slid by fine-only", result.constraint);
    std::printf("  error %.3f m, fitness %.3f\n", error_m, result.fitness);
    ASSERT_GT(error_m, 0.2) << "the premise: this run slides (if the fine stage now finds the room, pick another case)";
    EXPECT_GT(result.fitness, params.min_fitness);  // what fooled the old verdict
    EXPECT_FALSE(result.validity.valid);
    EXPECT_TRUE(result.validity.doubtful);
    // It names the way back: the shift that puts the room on its scan is the slide undone.
    const Eigen::Vector3d slide = (result.transform * scene.reconstruction_to_scan.inverse()).translation();
    EXPECT_LT((result.constraint.best_shift_m + slide).norm(), 0.06) << result.constraint.reason;
    const auto document = toJson(result, params);
    EXPECT_EQ(document["verdict"]["status"], "doubtful");
    EXPECT_TRUE(document["metrics"]["constraint"].is_object());

    // With the turn search on (the default), the slid room is found again: a turn of the room
    // moved so that its middle meets the scan's is the truth.
    params.turns.enabled = true;
    const RegistrationResult found = registerAssets(scene.reconstruction, scene.scan, params);
    EXPECT_LT(found.transform.translationErrorMetres(scene.reconstruction_to_scan), 0.02);
    EXPECT_TRUE(found.validity.valid);

    // The same room registered properly holds every direction.
    const RegistrationResult proper = registerAssets(scene.reconstruction, scene.scan, preset("paper-realworld"));
    print("sample registered", proper.constraint);
    EXPECT_TRUE(proper.validity.valid);
    EXPECT_TRUE(proper.constraint.judged);
    EXPECT_FALSE(proper.constraint.doubtful);
    EXPECT_EQ(toJson(proper, preset("paper-realworld"))["verdict"]["status"], "valid");
}

// Correct results on the shared real pairs keep reading valid: the check is no blanket doubt.
TEST(PoseConstraint, SharedRealPairsAtTheirReferencePosesAreHeld) {
    MRC_REQUIRE_SHARED_DATA("registration/smallgicp-source.ply");
    const auto source = io::load(test::sharedData("registration/smallgicp-source.ply"));
    const auto target = io::load(test::sharedData("registration/smallgicp-target.ply"));
    const Transform reference = readTransformFile(test::sharedData("registration/smallgicp-T_target_source.txt"));
    const PointCloud s = voxelDownsample(std::get<PointCloud>(source.data), 0.08f);
    const PointCloud t = voxelDownsample(std::get<PointCloud>(target.data), 0.08f);
    const PoseConstraint c = checkPoseConstraint(s, t, reference, 0.05);
    print("small_gicp LiDAR at reference", c);
    EXPECT_TRUE(c.judged);
    EXPECT_FALSE(c.doubtful) << c.reason;
}

namespace {

// A room whose height and depth are alike, so that a half turn about their diagonal lays its floor
// on its back wall and its ceiling on its front one, and still puts most of it on the scan: the
// ambiguity that turned the bench's office upside down.
struct AlmostCubicRoom {
    std::vector<Rectangle> planes = boxRoom(4.2, 2.75, 2.7);
    PointCloud source = voxelDownsample(samplePlanes(planes, 0.03, 0.005, 3), 0.08f);
    PointCloud target = voxelDownsample(samplePlanes(planes, 0.025, 0.01, 4), 0.08f);
    // The half turn about (0, 1, 1)/√2 through the room's middle.
    Transform turned() const {
        const Eigen::Vector3d centre(2.1, 1.35, 1.375);
        const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
        return Transform::fromQuaternionTranslation(Eigen::Quaterniond(r), centre - r * centre);
    }
};

}  // namespace

TEST(TurnSearch, ARoomPlacedOnItsWallIsTurnedBackAndOnePlacedRightIsLeft) {
    const AlmostCubicRoom room;
    const TurnSearch right = searchTurns(room.source, room.target, Transform{}, 0.05);
    std::printf("right: share %.3f, best turn %.3f, %zu candidates\n", right.result_share, right.best_share, right.candidates.size());
    ASSERT_TRUE(right.searched);
    EXPECT_GT(right.result_share, 0.9);
    EXPECT_TRUE(right.candidates.empty()) << "a turn beat the true placement: " << right.candidates.front().share;

    const TurnSearch wrong = searchTurns(room.source, room.target, room.turned(), 0.05);
    std::printf("turned: share %.3f, best turn %.3f, %zu candidates\n", wrong.result_share, wrong.best_share, wrong.candidates.size());
    ASSERT_TRUE(wrong.searched);
    EXPECT_GT(wrong.result_share, 0.3) << "the premise: the turned room still lies largely on the scan";
    ASSERT_FALSE(wrong.candidates.empty());
    const TurnCandidate& best = wrong.candidates.front();
    EXPECT_NEAR(best.angle_deg, 180.0, 1e-6);
    EXPECT_LT(best.transform.rotationErrorDegrees(Transform{}), 1.0);
    EXPECT_LT(best.transform.translation().norm(), 0.05);
    EXPECT_GT(best.share, wrong.result_share + TurnSearchParams{}.min_share_gain);
}

TEST(TurnSearch, ThePipelineTakesTheTurnedPlacementAndSaysSo) {
    const AlmostCubicRoom room;
    PipelineParams params = preset("paper-replica");
    params.coarse = CoarseMethod::None;  // start from the turned placement, as a wrong clique would
    const RegistrationResult result = registerAssets(room.source, room.target, params, room.turned());
    std::printf("fitness %.3f (before the turn %.3f), error %.3f m %.2f deg\n", result.fitness, result.turns.fitness_before,
                result.transform.translation().norm(), result.transform.rotationErrorDegrees(Transform{}));
    ASSERT_GE(result.turns.taken, 0);
    EXPECT_TRUE(result.validity.valid);
    EXPECT_LT(result.transform.translation().norm(), 0.02);
    EXPECT_LT(result.transform.rotationErrorDegrees(Transform{}), 0.5);
    EXPECT_GT(result.fitness, result.turns.fitness_before + params.turns.min_fitness_gain);
    bool said = false;
    for (const Message& reason : result.validity.reasons) said |= reason.text().rfind("turned:", 0) == 0;
    EXPECT_TRUE(said);
    const auto document = toJson(result, params);
    EXPECT_EQ(document["metrics"]["turns"]["taken"], result.turns.taken);
    EXPECT_TRUE(document["metrics"]["turns"]["transform_before"].is_object());

    // Switched off, the turned placement stays, and fits worse.
    params.turns.enabled = false;
    const RegistrationResult kept = registerAssets(room.source, room.target, params, room.turned());
    EXPECT_EQ(kept.turns.taken, -1);
    EXPECT_GT(kept.transform.rotationErrorDegrees(Transform{}), 170.0);
    EXPECT_LT(kept.fitness, result.fitness);
    EXPECT_TRUE(toJson(kept, params)["metrics"]["turns"].is_null());
}

// A bare box room, alike under its half turns: the registration at the truth cannot be told from
// the room turned round by the fit, and the verdict says so instead of calling it valid. The same
// room with a table in one corner (AlmostCubicRoom) stays valid.
TEST(TurnSearch, ABareBoxRoomThatLooksAlikeTurnedIsDoubtful) {
    std::vector<Rectangle> planes = boxRoom(4.2, 3.1, 2.7);
    planes.resize(6);  // walls, floor and ceiling: no table
    const PointCloud source = voxelDownsample(samplePlanes(planes, 0.03, 0.005, 3), 0.08f);
    const PointCloud target = voxelDownsample(samplePlanes(planes, 0.025, 0.01, 4), 0.08f);
    PipelineParams params = preset("paper-replica");
    params.coarse = CoarseMethod::None;
    const RegistrationResult bare = registerAssets(source, target, params, Transform{});
    std::string reasons;
    for (const auto& r : bare.validity.reasons) reasons += r.text() + "\n";
    std::printf("bare box: fitness %.3f; %s", bare.fitness, reasons.c_str());
    EXPECT_LT(bare.transform.rotationErrorDegrees(Transform{}), 0.5) << "the premise: it stays at the truth";
    EXPECT_FALSE(bare.validity.valid);
    EXPECT_TRUE(bare.validity.doubtful);
    EXPECT_NE(reasons.find("alike turned"), std::string::npos) << reasons;
    ASSERT_GE(bare.turns.alike, 0);

    // With its table (5 % of the surface), turned it fits 94 % against 99.8 %: valid.
    const AlmostCubicRoom furnished;
    const RegistrationResult right = registerAssets(furnished.source, furnished.target, params, Transform{});
    EXPECT_TRUE(right.validity.valid) << (right.validity.reasons.empty() ? "" : right.validity.reasons.back().text());
    EXPECT_LT(right.turns.alike, 0);
}

TEST(TurnSearch, TooFewPointsAreNotSearchedAndBadParametersAreRefused) {
    PointCloud few;
    for (int i = 0; i < 5; ++i) few.addPoint(Eigen::Vector3f(float(i), 0, 0));
    EXPECT_FALSE(searchTurns(few, few, Transform{}, 0.05).searched);
    EXPECT_THROW(searchTurns(few, few, Transform{}, -1.0), ParameterError);
    // A plane alone has no second axis; it is searched all the same, and nothing beats the truth
    // (turned over, it lies on itself: those turns come back as alike, for the doubt check).
    const PointCloud floor = samplePlanes({{{0, 0, 0}, {3, 0, 0}, {0, 0, 3}}}, 0.05, 0.002, 5);
    const TurnSearch flat = searchTurns(floor, floor, Transform{}, 0.05);
    EXPECT_TRUE(flat.searched);
    for (const TurnCandidate& c : flat.candidates)
        EXPECT_LT(c.share, flat.result_share + TurnSearchParams{}.min_share_gain) << c.angle_deg << " degrees beat the truth";
}
