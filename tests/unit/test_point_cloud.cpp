#include "mrc/model/point_cloud.h"
#include "mrc/model/triangle_mesh.h"
#include "mrc/util/error.h"

#include <gtest/gtest.h>

TEST(PointCloud, ScalarFieldsAndCompaction) {
    mrc::PointCloud cloud;
    cloud.addPoint({0, 0, 0});
    cloud.addPoint({1, 0, 0});
    cloud.addPoint({2, 0, 0});
    auto& intensity = cloud.addScalarField("intensity");
    intensity.values = {10, 20, 30};
    EXPECT_THROW(cloud.addScalarField("intensity"), mrc::Error);
    const std::uint8_t keep[] = {0, 1, 1};
    cloud.compact(keep);
    ASSERT_EQ(cloud.size(), 2u);
    EXPECT_EQ(cloud.position(0).x(), 1.0f);
    EXPECT_EQ(cloud.findScalarField("intensity")->values[1], 30.0f);
    EXPECT_EQ(cloud.memoryBytes(), 2u * 4u * sizeof(float));
    cloud.validate();
}

TEST(PointCloud, ValidateCatchesMismatch) {
    mrc::PointCloud cloud;
    cloud.addPoint({0, 0, 0});
    cloud.normals = {0, 0};
    EXPECT_THROW(cloud.validate(), mrc::Error);
}

TEST(TriangleMesh, NormalsAreaAndValidation) {
    mrc::TriangleMesh mesh;
    mesh.vertices = {0, 0, 0, 2, 0, 0, 0, 2, 0};
    mesh.faces = {0, 1, 2};
    EXPECT_DOUBLE_EQ(mesh.surfaceArea(), 2.0);
    mesh.computeVertexNormals();
    EXPECT_FLOAT_EQ(mesh.normals[2], 1.0f);
    mesh.validate();
    mesh.faces = {0, 1, 3};
    EXPECT_THROW(mesh.validate(), mrc::Error);
}
