#include "mrc/model/scene.h"
#include "mrc/util/error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

TEST(Scene, NamesAreUnique) {
    mrc::Scene scene;
    scene.add({"room", "room.ply", "", mrc::AssetKind::PointCloud});
    EXPECT_THROW(scene.add({"room", "other.ply", "", mrc::AssetKind::PointCloud}), mrc::ParameterError);
    EXPECT_EQ(scene.uniqueName("room"), "room 2");
    EXPECT_TRUE(scene.remove("room"));
    EXPECT_EQ(scene.size(), 0u);
}

TEST(Scene, KindMustMatchData) {
    mrc::Scene scene;
    mrc::Asset asset{"splats", "s.ply", "", mrc::AssetKind::PointCloud};
    asset.data = std::make_shared<const mrc::AssetData>(mrc::GaussianCloud{});
    EXPECT_THROW(scene.add(asset), mrc::ParameterError);
}

TEST(Scene, JsonRoundTrip) {
    mrc::Scene scene;
    mrc::Asset asset{"cornell", "cornell.obj", "xxh3-128:00", mrc::AssetKind::Mesh, mrc::LengthUnit::Millimetres};
    asset.import_transform = mrc::Transform::fromWxyz({0.5, 0.5, 0.5, 0.5}, Eigen::Vector3d(1, 2, 3));
    scene.add(asset);
    const nlohmann::json json = mrc::toJson(scene);
    const mrc::Scene back = mrc::sceneFromJson(json);
    ASSERT_EQ(back.size(), 1u);
    const mrc::Asset& read = back.assets()[0];
    EXPECT_EQ(read.name, "cornell");
    EXPECT_EQ(read.units, mrc::LengthUnit::Millimetres);
    EXPECT_EQ(read.kind, mrc::AssetKind::Mesh);
    EXPECT_TRUE(read.import_transform.isApprox(asset.import_transform, 1e-12));
    EXPECT_DOUBLE_EQ(mrc::metresPerUnit(read.units), 0.001);
}

TEST(Scene, MalformedJsonIsAParameterError) {
    EXPECT_THROW(mrc::sceneFromJson(nlohmann::json::parse(R"({"assets":[{"name":"a"}]})")), mrc::ParameterError);
    EXPECT_THROW(mrc::transformFromJson(nlohmann::json::parse(R"({"matrix_row_major":[[1,0,0]]})")), mrc::ParameterError);
}
