#include "mrc/eval/trajectory.h"
#include "mrc/util/error.h"
#include "test_helpers.h"

using namespace mrc;

TEST(Trajectory, TumFreiburg1XyzAgainstEvosReference) {
    MRC_REQUIRE_SHARED_DATA("trajectories/evo-freiburg1_xyz-groundtruth.txt");
    const auto reference = eval::readTumTrajectory(test::sharedData("trajectories/evo-freiburg1_xyz-groundtruth.txt"));
    const auto estimate = eval::readTumTrajectory(test::sharedData("trajectories/evo-freiburg1_xyz-ORB_kf_mono.txt"));
    const auto sim3 = eval::alignTrajectories(reference, estimate, true);
    // The shared README's reference (evo): 32 pairs, s = 1.105622, t = (1.299967, 0.543835, 1.592663),
    // APE RMSE 0.009755 m; without scale 0.024302 m.
    EXPECT_EQ(sim3.pairs, 32u);
    EXPECT_NEAR(sim3.estimate_to_reference.scale(), 1.105622, 1e-5);
    EXPECT_NEAR(sim3.estimate_to_reference.translation().x(), 1.299967, 1e-5);
    EXPECT_NEAR(sim3.estimate_to_reference.translation().y(), 0.543835, 1e-5);
    EXPECT_NEAR(sim3.estimate_to_reference.translation().z(), 1.592663, 1e-5);
    EXPECT_NEAR(sim3.ape_rmse_m, 0.009755, 1e-5);
    const auto se3 = eval::alignTrajectories(reference, estimate, false);
    EXPECT_NEAR(se3.ape_rmse_m, 0.024302, 1e-5);
}

TEST(Trajectory, ExactRecoveryOfAKnownSimilarity) {
    const Transform truth = Transform::fromWxyz({0.7, 0.1, -0.5, 0.3}, Eigen::Vector3d(2, -1, 0.5), 0.37);
    eval::Trajectory reference, estimate;
    for (int i = 0; i < 20; ++i) {
        const Pose pose = Transform::fromWxyz({1, 0.01 * i, 0, 0}, Eigen::Vector3d(std::sin(i), 0.1 * i, std::cos(0.5 * i)));
        reference.push_back({0.1 * i, pose});
        estimate.push_back({0.1 * i + 0.003, truth.inverse() * pose});
    }
    const auto alignment = eval::alignTrajectories(reference, estimate);
    EXPECT_TRUE(alignment.estimate_to_reference.isApprox(truth, 1e-9));
    EXPECT_LT(alignment.ape_rmse_m, 1e-9);
}

TEST(Trajectory, PoseErrorAndBadInput) {
    const Pose a = Transform::fromQuaternionTranslation(Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ())),
                                                       Eigen::Vector3d(1, 2, 3));
    const auto error = eval::poseError(a, Transform());
    EXPECT_NEAR(error.translation_m, std::sqrt(14.0), 1e-12);
    EXPECT_NEAR(error.rotation_deg, 0.1 * 180.0 / M_PI, 1e-9);
    const std::string dir = test::tempDir("trajectory");
    test::writeText(dir + "/bad.txt", "# t tx ty tz qx qy qz qw\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 0\n");
    try {
        eval::readTumTrajectory(dir + "/bad.txt");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    }
    EXPECT_THROW(eval::alignTrajectories({}, {}), ParameterError);
}
