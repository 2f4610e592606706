#include "mrc/inspect/asset_info.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace mrc;

TEST(Inspect, AnisotropyStatistics) {
    GaussianCloud g;
    g.resize(4, 0);
    const float rho[4] = {1e-8f, 1e-3f, 1e-2f, 1.0f};
    for (int i = 0; i < 4; ++i) {
        g.log_scales[3 * i] = 0.0f;
        g.log_scales[3 * i + 1] = 0.0f;
        g.log_scales[3 * i + 2] = std::log(rho[i]);
    }
    const auto stats = inspect::anisotropyStats(g);
    ASSERT_TRUE(stats);
    EXPECT_NEAR(stats->min, 1e-8, 1e-12);
    EXPECT_NEAR(stats->max, 1.0, 1e-6);
    EXPECT_NEAR(stats->median, 0.5 * (1e-3 + 1e-2), 1e-6);  // even count: mean of the middle two
    ASSERT_EQ(stats->histogram.size(), 14u);
    EXPECT_EQ(stats->histogram[0], 1u);   // 1e-8 clamps into the first bin
    EXPECT_EQ(stats->histogram[8], 1u);   // log10 = -3 -> bin (−3 + 7) * 2 = 8
    EXPECT_EQ(stats->histogram[10], 1u);  // log10 = -2
    EXPECT_EQ(stats->histogram[13], 1u);  // log10 = 0 falls in the last bin
    EXPECT_FALSE(inspect::anisotropyStats(GaussianCloud{}));
}

TEST(Inspect, DescribeAPointCloud) {
    io::LoadResult loaded{PointCloud{}, "ply", {}, LengthUnit::Metres};
    auto& cloud = std::get<PointCloud>(loaded.data);
    cloud.addPoint({-1, 0, 2});
    cloud.addPoint({3, 5, -2});
    const inspect::AssetInfo info = inspect::describe("mem.ply", loaded);
    EXPECT_EQ(info.count, 2u);
    EXPECT_EQ(info.bounds.min, Eigen::Vector3d(-1, 0, -2));
    EXPECT_EQ(info.bounds.max, Eigen::Vector3d(3, 5, 2));
    const auto json = inspect::toJson(info);
    EXPECT_EQ(json["kind"], "point_cloud");
    EXPECT_NE(inspect::toText(info).find("points"), std::string::npos);
}
