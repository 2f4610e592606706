#include "mrc/io/load.h"
#include "mrc/io/mesh_writers.h"
#include "mrc/util/error.h"
#include "test_helpers.h"

using namespace mrc;

TEST(Meshes, CornellBoxObjInMillimetres) {
    MRC_REQUIRE_SHARED_DATA("meshes/tinyobjloader-cornell_box.obj");
    const io::LoadResult loaded = io::load(test::sharedData("meshes/tinyobjloader-cornell_box.obj"));
    const auto& mesh = std::get<TriangleMesh>(loaded.data);
    EXPECT_EQ(mesh.faceCount(), 36u);  // 18 quads, triangulated
    EXPECT_EQ(loaded.units, LengthUnit::Millimetres);  // no unit in OBJ; 556 x 549 x 559 units
    ASSERT_FALSE(loaded.report.warnings.empty());
    EXPECT_NE(loaded.report.warnings[0].text().find("spans 559 units"), std::string::npos) << loaded.report.warnings[0];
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
    EXPECT_EQ(loaded.up_axis, "+y");
    EXPECT_TRUE(loaded.up_axis_by_format);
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

TEST(Meshes, ObjCornersPolygonsNegativeIndicesAndTextures) {
    const std::string dir = test::tempDir("obj");
    // A 2x2 RGB PNG texture.
    test::writeText(dir + "/room.mtl", "newmtl wall\nKd 0.5 0.25 1\nmap_Kd -s 1 1 1 tex.png\nnewmtl floor\nKd 1 1 1\nd 0.5\n");
    {
        const unsigned char png[] = {
            0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
            0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x02, 0x00, 0x00, 0x00, 0xfd, 0xd4, 0x9a, 0x73, 0x00, 0x00, 0x00,
            0x11, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xc0, 0xf0, 0x1f, 0x8c, 0x80, 0x18, 0x00,
            0x1d, 0xf0, 0x03, 0xfd, 0xd3, 0xd0, 0x7d, 0x26, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42,
            0x60, 0x82};
        std::ofstream out(dir + "/tex.png", std::ios::binary);
        out.write(reinterpret_cast<const char*>(png), sizeof png);
    }
    test::writeText(dir + "/room.obj",
                    "mtllib room.mtl\n"
                    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                    "vn 0 0 1\n"
                    "usemtl wall\n"
                    "f 1/1/1 2/2/1 3/3/1 4/4/1\n"     // a quad: two triangles
                    "usemtl floor\n"
                    "f -4/5/1 -2/3/1 -1/4/1\n"        // negative indices; corner 1 reuses v1 with another uv
                    "f 1/1/1 2/2/1 9/1/1\n");         // out of range: skipped with a warning
    const io::LoadResult loaded = io::load(dir + "/room.obj");
    const auto& mesh = std::get<TriangleMesh>(loaded.data);
    EXPECT_EQ(mesh.faceCount(), 3u);
    EXPECT_EQ(mesh.vertexCount(), 5u);  // (1,1) (2,2) (3,3) (4,4) and (1,5)
    EXPECT_EQ(mesh.uvs.size(), 10u);
    ASSERT_EQ(mesh.materials.size(), 2u);
    EXPECT_EQ(mesh.face_materials[0], 0);
    EXPECT_EQ(mesh.face_materials[2], 1);
    EXPECT_FLOAT_EQ(mesh.materials[0].diffuse_color.y(), 0.25f);
    EXPECT_FLOAT_EQ(mesh.materials[1].opacity, 0.5f);
    ASSERT_EQ(mesh.textures.size(), 1u);
    EXPECT_EQ(mesh.textures[0].width, 2);
    EXPECT_EQ(mesh.materials[0].diffuse_texture, 0);
    ASSERT_EQ(loaded.report.warnings.size(), 1u);
    EXPECT_NE(loaded.report.warnings[0].text().find("skipped 1 faces"), std::string::npos);
    mesh.validate();
    test::writeText(dir + "/bad.obj", "v 0 0 0\nv 1 x 0\n");
    try {
        io::load(dir + "/bad.obj");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
}

// A PLY mesh states no unit either: over 100 units across it is taken as millimetres with a
// warning that quotes its real extent, and units=m overrides (both were ignored by the PLY reader).
TEST(Meshes, PlyMeshUnitsAreGuessedAndOverridable) {
    const std::string dir = test::tempDir("ply_mesh_units");
    const std::string path = dir + "/box.ply";
    test::writeText(path, "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                          "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                          "0 0 0\n556 0 0\n556 549 0\n0 549 559\n3 0 1 2\n3 0 2 3\n");
    const io::LoadResult guessed = io::load(path);
    ASSERT_TRUE(std::holds_alternative<TriangleMesh>(guessed.data));
    EXPECT_EQ(guessed.units, LengthUnit::Millimetres);
    ASSERT_EQ(guessed.report.warnings.size(), 1u);
    EXPECT_NE(guessed.report.warnings[0].text().find("spans 559 units"), std::string::npos) << guessed.report.warnings[0];
    io::LoadOptions metres;
    metres.options.set("units", std::string("m"));
    const io::LoadResult as_metres = io::load(path, metres);
    EXPECT_EQ(as_metres.units, LengthUnit::Metres);
    EXPECT_TRUE(as_metres.report.warnings.empty());
    // A small PLY mesh is metres without a word.
    test::writeText(dir + "/small.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                        "0 0 0\n5 0 0\n0 5 0\n3 0 1 2\n");
    EXPECT_EQ(io::load(dir + "/small.ply").units, LengthUnit::Metres);
}

TEST(MeshWriters, PlyAndObjReadBackTheSameMesh) {
    MRC_REQUIRE_SHARED_DATA("meshes/habitat-simple_room.glb");
    const io::LoadResult loaded = io::load(test::sharedData("meshes/habitat-simple_room.glb"));
    const auto& mesh = std::get<TriangleMesh>(loaded.data);
    const std::string dir = test::tempDir("mesh_writers");
    for (const char* name : {"room.ply", "room.obj"}) {
        io::save(dir + "/" + name, loaded.data);  // by extension: ply-mesh, obj
        const io::LoadResult back = io::load(dir + "/" + name);
        const auto* again = std::get_if<TriangleMesh>(&back.data);
        ASSERT_NE(again, nullptr) << name;
        ASSERT_EQ(again->faceCount(), mesh.faceCount()) << name;
        // Readers may weld or split vertices: compare the triangles' corners.
        double worst = 0.0;
        for (std::size_t f = 0; f < mesh.faceCount(); ++f)
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, static_cast<double>((again->vertex(again->faces[3 * f + k]) - mesh.vertex(mesh.faces[3 * f + k])).norm()));
        EXPECT_LT(worst, 1e-5) << name;
    }
}

TEST(MeshWriters, SplatCentresKeepColourAndOpacity) {
    GaussianCloud g;
    g.resize(2, 0);
    g.setSplat(0, {1, 2, 3}, Eigen::Quaterniond::Identity(), {0.1, 0.1, 0.01}, 0.25, {1.0, 0.0, 0.5});
    g.setSplat(1, {-1, 0, 0}, Eigen::Quaterniond::Identity(), {0.1, 0.1, 0.1}, 0.9, {0.0, 1.0, 0.0});
    const PointCloud p = io::splatCentres(g);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_FLOAT_EQ(p.positions[2], 3.0f);
    EXPECT_EQ(p.colors[0], 255);
    EXPECT_EQ(p.colors[1], 0);
    EXPECT_EQ(p.colors[4], 255);
    ASSERT_EQ(p.scalar_fields.size(), 2u);
    EXPECT_NEAR(p.scalar_fields[0].values[0], 0.25, 1e-5);
    EXPECT_NEAR(p.scalar_fields[1].values[0], 0.1, 1e-4);  // ρ = 0.01 / 0.1
}
