#include "mrc/io/load.h"
#include "mrc/util/error.h"
#include "test_helpers.h"

using namespace mrc;

TEST(Meshes, CornellBoxObjInMillimetres) {
    MRC_REQUIRE_SHARED_DATA("meshes/tinyobjloader-cornell_box.obj");
    const io::LoadResult loaded = io::load(test::sharedData("meshes/tinyobjloader-cornell_box.obj"));
    const auto& mesh = std::get<TriangleMesh>(loaded.data);
    EXPECT_EQ(mesh.faceCount(), 36u);  // 18 quads, triangulated
    EXPECT_EQ(loaded.units, LengthUnit::Millimetres);  // no unit in OBJ; 556 units across
    EXPECT_GE(mesh.materials.size(), 5u);
    float max_x = 0;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) max_x = std::max(max_x, mesh.vertex(v).x());
    EXPECT_NEAR(max_x, 556.0f, 1e-3f);
    mesh.validate();
    // Told it is in metres, it stays so, without the warning.
    io::LoadOptions metres;
    metres.options.set("units", std::string("m"));
    const io::LoadResult as_metres = io::load(test::sharedData("meshes/tinyobjloader-cornell_box.obj"), metres);
    EXPECT_EQ(as_metres.units, LengthUnit::Metres);
}

TEST(Meshes, TexturedGlb) {
    MRC_REQUIRE_SHARED_DATA("meshes/assimp-BoxTextured.glb");
    const io::LoadResult loaded = io::load(test::sharedData("meshes/assimp-BoxTextured.glb"));
    const auto& mesh = std::get<TriangleMesh>(loaded.data);
    EXPECT_EQ(mesh.vertexCount(), 24u);
    EXPECT_EQ(mesh.faceCount(), 12u);
    EXPECT_EQ(loaded.units, LengthUnit::Metres);
    EXPECT_EQ(loaded.up_axis, "y");
    ASSERT_EQ(mesh.textures.size(), 1u);
    EXPECT_GT(mesh.textures[0].width, 0);
    EXPECT_EQ(mesh.uvs.size(), 2 * mesh.vertexCount());
    bool textured = false;
    for (const auto& m : mesh.materials) textured = textured || m.diffuse_texture == 0;
    EXPECT_TRUE(textured);
}

TEST(Meshes, HabitatRoomGlbIsZUpContent) {
    MRC_REQUIRE_SHARED_DATA("meshes/habitat-simple_room.glb");
    const io::LoadResult loaded = io::load(test::sharedData("meshes/habitat-simple_room.glb"));
    const auto& mesh = std::get<TriangleMesh>(loaded.data);
    EXPECT_GT(mesh.faceCount(), 50u);
    // Floor to ceiling along z: about 2.2 m, while x and y span the room's 10 m.
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        lo = lo.cwiseMin(mesh.vertex(v));
        hi = hi.cwiseMax(mesh.vertex(v));
    }
    EXPECT_NEAR(hi.z() - lo.z(), 2.21f, 0.05f);
    EXPECT_GT(hi.x() - lo.x(), 10.0f);
}

TEST(Meshes, BrokenMeshFilesAreErrors) {
    const std::string dir = test::tempDir("mesh_bad");
    test::writeText(dir + "/empty.obj", "# nothing\n");
    EXPECT_THROW(io::load(dir + "/empty.obj"), FileError);
    test::writeText(dir + "/bad.glb", "glTF\x02\0\0\0garbage");
    EXPECT_THROW(io::load(dir + "/bad.glb"), FileError);
}
