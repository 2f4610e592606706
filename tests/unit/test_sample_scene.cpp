#include "mrc/inspect/asset_info.h"
#include "mrc/sample/sample_scene.h"
#include "mrc/util/hash.h"
#include "test_helpers.h"

using namespace mrc;

TEST(SampleScene, DeterministicForASeed) {
    sample::SampleSceneParams params;
    params.scan_points = 2000;
    params.splats = 1000;
    const auto a = sample::generateSampleScene(params);
    const auto b = sample::generateSampleScene(params);
    EXPECT_EQ(a.scan.positions, b.scan.positions);
    EXPECT_EQ(a.reconstruction.means, b.reconstruction.means);
    params.seed = 8;
    const auto c = sample::generateSampleScene(params);
    EXPECT_NE(a.scan.positions, c.scan.positions);
    // Same bytes on disk too.
    const auto files_a = sample::writeSampleScene(a, test::tempDir("sample_a"));
    const auto files_b = sample::writeSampleScene(b, test::tempDir("sample_b"));
    EXPECT_EQ(contentHashOfFile(files_a.scan), contentHashOfFile(files_b.scan));
    EXPECT_EQ(contentHashOfFile(files_a.reconstruction), contentHashOfFile(files_b.reconstruction));
}

TEST(SampleScene, GroundTruthMapsReconstructionOntoTheRoom) {
    sample::SampleSceneParams params;
    params.scan_points = 1000;
    params.splats = 2000;
    params.floater_fraction = 0.0;
    params.splat_position_noise_m = 0.0;
    const auto scene = sample::generateSampleScene(params);
    // Every splat centre, moved back by the ground truth, lies inside the room's box.
    for (std::size_t i = 0; i < scene.reconstruction.size(); ++i) {
        const Eigen::Vector3d p = scene.reconstruction_to_scan.apply(scene.reconstruction.mean(i).cast<double>());
        EXPECT_GE(p.x(), -1e-4);
        EXPECT_LE(p.x(), params.room_width_m + 1e-4);
        EXPECT_GE(p.y(), -1e-4);
        EXPECT_LE(p.y(), params.room_height_m + 1e-4);
    }
    EXPECT_NEAR(scene.reconstruction_to_scan.rotationErrorDegrees(Transform()), params.offset_rotation_deg, 1e-6);
    // Surface splats are flat: the median anisotropy is well below 0.2.
    const auto stats = inspect::anisotropyStats(scene.reconstruction);
    EXPECT_LT(stats->median, 0.2);
}
