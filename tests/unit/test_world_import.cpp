// The world frame: every file comes in scaled to metres with +y up, the SH turn with their
// splats, what our writers write reads back where it was, and every transform file an export
// writes reads back to the same placement.
#include "test_helpers.h"

#include "mrc/io/ply_formats.h"
#include "mrc/io/world_import.h"
#include "mrc/model/apply_transform.h"
#include "mrc/model/sh_basis.h"
#include "mrc/document/registration_document.h"
#include "mrc/render/splat_math.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <limits>
#include <random>

using namespace mrc;

namespace {

inline Eigen::AlignedBox3d boundsOf(const AssetData& data) { return placedBounds(positionsOf(data)); }

GaussianCloud randomSplats(std::size_t n, int degree, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    GaussianCloud g;
    g.resize(n, degree);
    for (std::size_t i = 0; i < n; ++i)
        g.setSplat(i, {u(rng), u(rng) + 2.0, u(rng)}, Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized(),
                   {0.01 + 0.02 * std::abs(u(rng)), 0.02, 0.005}, 0.7, {0.5, 0.4, 0.3});
    for (float& c : g.sh_rest) c = static_cast<float>(0.3 * u(rng));
    return g;
}

}  // namespace

TEST(WorldFrame, EachUpAxisTurnsToPlusYByAProperRotation) {
    for (const char* name : {"+x", "-x", "+y", "-y", "+z", "-z"}) {
        const UpAxis up = upAxisFromString(name);
        EXPECT_STREQ(toString(up), name);
        const Eigen::Matrix3d r = rotationToWorld(up);
        EXPECT_NEAR(r.determinant(), 1.0, 1e-12) << name;
        EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12) << name;
        EXPECT_LT((r * upVector(up) - Eigen::Vector3d::UnitY()).norm(), 1e-12) << name;
    }
    EXPECT_EQ(upAxisFromString("Z"), UpAxis::PosZ);
    EXPECT_THROW(upAxisFromString("up"), ParameterError);
    // Blender's z-up to y-up: (x, y, z) -> (x, z, -y).
    EXPECT_LT((rotationToWorld(UpAxis::PosZ) * Eigen::Vector3d(1, 2, 3) - Eigen::Vector3d(1, 3, -2)).norm(), 1e-12);
}

TEST(WorldFrame, ShCoefficientsTurnWithTheSplats) {
    // f'(R d) must equal f(d): the colour seen from a direction turns with the model.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
    for (int degree = 1; degree <= 3; ++degree) {
        GaussianCloud g = randomSplats(20, degree, 7u + static_cast<std::uint32_t>(degree));
        const GaussianCloud before = g;
        applyTransform(g, Transform::fromQuaternionTranslation(Eigen::Quaterniond(r), Eigen::Vector3d(0.1, 0.2, 0.3)));
        const int k = shRestCoefficientCount(degree);
        double worst = 0.0;
        for (std::size_t i = 0; i < g.size(); ++i)
            for (const Eigen::Vector3f& d : {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0.6f, -0.8f, 0), Eigen::Vector3f(-0.48f, 0.6f, 0.64f)}) {
                const Eigen::Vector3f was = render::shColour(degree, &before.sh_dc[3 * i], &before.sh_rest[i * k * 3], d);
                const Eigen::Vector3f now = render::shColour(degree, &g.sh_dc[3 * i], &g.sh_rest[i * k * 3], (r.cast<float>() * d).normalized());
                worst = std::max(worst, static_cast<double>((was - now).cwiseAbs().maxCoeff()));
            }
        EXPECT_LT(worst, 1e-4) << "degree " << degree;
        // And it is no identity: the coefficients changed.
        EXPECT_GT((Eigen::Map<const Eigen::VectorXf>(g.sh_rest.data(), k * 3) - Eigen::Map<const Eigen::VectorXf>(before.sh_rest.data(), k * 3)).norm(), 1e-3);
    }
}

TEST(WorldImport, MillimetreMeshIsInMetresEverywhere) {
    MRC_REQUIRE_SHARED_DATA("meshes/tinyobjloader-cornell_box.obj");
    const std::string path = test::sharedData("meshes/tinyobjloader-cornell_box.obj");
    const io::LoadResult raw = io::load(path);
    const io::LoadResult world = io::loadIntoWorld(path);
    EXPECT_EQ(world.units, LengthUnit::Millimetres);
    EXPECT_NEAR(world.import_transform.scale(), 0.001, 1e-12);
    const Eigen::AlignedBox3d b = boundsOf(world.data);
    EXPECT_NEAR(b.max().x(), 0.556, 1e-4);
    EXPECT_NEAR(b.max().y(), 0.5488, 1e-4);  // the box stands on its floor: y is up in the OBJ
    EXPECT_NEAR(b.max().z(), 0.5592, 1e-4);
    EXPECT_NEAR(boundsOf(raw.data).max().x(), 556.0, 1e-3);  // load() keeps the file's numbers for convert
    ASSERT_FALSE(world.report.warnings.empty());
    EXPECT_NE(world.report.warnings[0].text().find("spans 559 units"), std::string::npos) << world.report.warnings[0];
    io::LoadOptions metres;
    metres.options.set("units", std::string("m"));
    EXPECT_NEAR(boundsOf(io::loadIntoWorld(path, metres).data).max().x(), 556.0, 1e-3);
}

TEST(WorldImport, UpAxesOfTheSharedFiles) {
    MRC_REQUIRE_SHARED_DATA("meshes/habitat-simple_room.glb");
    // habitat's room is z-up inside a glTF (whose specification says +y): its shape says so.
    const io::LoadResult room = io::loadIntoWorld(test::sharedData("meshes/habitat-simple_room.glb"));
    EXPECT_EQ(room.world_up, "+z");
    EXPECT_NE(room.world_up_reason.text().find("guessed from the shape"), std::string::npos) << room.world_up_reason;
    const Eigen::AlignedBox3d rb = boundsOf(room.data);
    EXPECT_NEAR(rb.sizes().y(), 2.2149, 1e-3);  // the room's height is now along +y
    EXPECT_NEAR(rb.min().y(), -0.0614, 1e-3);   // its floor near 0, ceiling above
    // The user's word wins.
    io::LoadOptions keep;
    keep.up = "+y";
    const io::LoadResult as_file = io::loadIntoWorld(test::sharedData("meshes/habitat-simple_room.glb"), keep);
    EXPECT_EQ(as_file.world_up, "+y");
    EXPECT_NEAR(boundsOf(as_file.data).sizes().z(), 2.2149, 1e-3);
    // The studio keeps the choice among the import options: the same.
    io::LoadOptions in_options;
    in_options.options.set("up", std::string("+y"));
    EXPECT_EQ(io::loadIntoWorld(test::sharedData("meshes/habitat-simple_room.glb"), in_options).world_up, "+y");

    MRC_REQUIRE_SHARED_DATA("gaussians/biker.spz");
    // The biker (RDF, y down): stands on y = 0 and reaches up to +3.18 m.
    const io::LoadResult biker = io::loadIntoWorld(test::sharedData("gaussians/biker.spz"));
    EXPECT_EQ(biker.world_up, "-y");
    const Eigen::AlignedBox3d bb = boundsOf(biker.data);
    EXPECT_NEAR(bb.min().y(), 0.0, 1e-3);
    EXPECT_NEAR(bb.max().y(), 3.1802, 1e-3);
    EXPECT_EQ(std::get<GaussianCloud>(biker.data).convention, AxisConvention::RUB);

    MRC_REQUIRE_SHARED_DATA("meshes/assimp-BoxTextured.glb");
    // A small glTF keeps its specification's +y.
    EXPECT_EQ(io::loadIntoWorld(test::sharedData("meshes/assimp-BoxTextured.glb")).world_up, "+y");
    MRC_REQUIRE_SHARED_DATA("registration/pcl-office1_keypoints.pcd");
    EXPECT_EQ(io::loadIntoWorld(test::sharedData("registration/pcl-office1_keypoints.pcd")).world_up, "+z");  // the office's floor plan is x-y

    MRC_REQUIRE_SHARED_DATA("scans/open3d-redwood-livingroom-fragment.pcd");
    // Redwood's RGB-D fragment is in a depth camera's axes (y down): 68 % of its normals face a
    // viewer looking along +z, none the other way. With +y its painting hung upside down.
    const io::LoadResult fragment = io::loadIntoWorld(test::sharedData("scans/open3d-redwood-livingroom-fragment.pcd"));
    EXPECT_EQ(fragment.world_up, "-y");
    EXPECT_NE(fragment.world_up_reason.text().find("guessed from the normals"), std::string::npos) << fragment.world_up_reason;
    ASSERT_FALSE(fragment.report.warnings.empty()) << "a guess is said";
    // Clouds whose normals face every way keep +y: the bunny, the small_gicp LiDAR pair.
    for (const char* file : {"registration/pcl-bun0.pcd", "registration/smallgicp-source.ply", "registration/smallgicp-target.ply"})
        EXPECT_EQ(io::loadIntoWorld(test::sharedData(file)).world_up_reason.text().find("guessed from the normals"), std::string::npos) << file;
}

TEST(WorldImport, NormalsFacingOneWayTellADepthCamerasFrameOnlyWhenTheyFaceMinusZ) {
    // A 2 x 1.5 m wall 1.2 m in front of a camera at the origin, normals toward it.
    PointCloud wall;
    wall.resize(2000, /*with_normals=*/true);
    for (std::size_t i = 0; i < wall.size(); ++i) {
        wall.positions[3 * i] = -1.0f + 2.0f * static_cast<float>(i % 50) / 49.0f;
        wall.positions[3 * i + 1] = -0.75f + 1.5f * static_cast<float>(i / 50) / 39.0f;
        wall.positions[3 * i + 2] = 1.2f;
        wall.normals[3 * i + 2] = -1.0f;
    }
    UpAxis up = UpAxis::PosY;
    Message reason;
    ASSERT_TRUE(io::upAxisFromViewDirection(wall.normals, up, reason));
    EXPECT_EQ(up, UpAxis::NegY);
    // Facing +z (an OpenGL camera, or a z-up ground scan seen from above): nothing is decided.
    PointCloud facing_plus = wall;
    for (std::size_t i = 0; i < facing_plus.size(); ++i) facing_plus.normals[3 * i + 2] = 1.0f;
    EXPECT_FALSE(io::upAxisFromViewDirection(facing_plus.normals, up, reason));
    // Unoriented normals (half each way) decide nothing either, and neither do NaNs.
    PointCloud unoriented = wall;
    for (std::size_t i = 0; i < unoriented.size(); i += 2) unoriented.normals[3 * i + 2] = 1.0f;
    EXPECT_FALSE(io::upAxisFromViewDirection(unoriented.normals, up, reason));
    PointCloud none = wall;
    for (float& v : none.normals) v = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(io::upAxisFromViewDirection(none.normals, up, reason));
    EXPECT_FALSE(io::upAxisFromViewDirection(FloatArray{}, up, reason));
}

TEST(WorldImport, PlyHeaderStatesTheVerticalAxis) {
    const std::string dir = test::tempDir("world_import_ply");
    GaussianCloud g = randomSplats(50, 0, 3);
    io::writePlyGaussians(dir + "/rdf.ply", g);  // no statement: COLMAP's axes
    EXPECT_EQ(io::loadIntoWorld(dir + "/rdf.ply").world_up, "-y");
    g.comments = {"Generated by Nerfstudio", "Vertical Axis: z"};
    io::writePlyGaussians(dir + "/ns.ply", g);
    const io::LoadResult ns = io::loadIntoWorld(dir + "/ns.ply");
    EXPECT_EQ(ns.world_up, "+z");
    EXPECT_EQ(ns.world_up_reason.text(), "the file states +z");
    g.comments = {"Exported from Brush", "Vertical axis: 0 -1 0"};
    io::writePlyGaussians(dir + "/brush.ply", g);
    EXPECT_EQ(io::loadIntoWorld(dir + "/brush.ply").world_up, "-y");
    io::LoadOptions bad;
    bad.up = "sideways";
    EXPECT_THROW(io::loadIntoWorld(dir + "/brush.ply", bad), ParameterError);
}

TEST(WorldImport, WhatWeWriteReadsBackWhereItWas) {
    // World-frame splats saved as PLY and .splat come back in the same place (a saved aligned
    // model must not turn over when opened again).
    const std::string dir = test::tempDir("world_import_roundtrip");
    GaussianCloud g = randomSplats(40, 1, 5);
    io::writePlyGaussians(dir + "/colmap.ply", g);
    const io::LoadResult first = io::loadIntoWorld(dir + "/colmap.ply");  // turned from RDF
    const auto& world = std::get<GaussianCloud>(first.data);
    for (const char* name : {"again.ply", "again.splat", "again.spz"}) {
        io::save(dir + "/" + name, first.data);
        const io::LoadResult second = io::loadIntoWorld(dir + "/" + name);
        const auto& back = std::get<GaussianCloud>(second.data);
        ASSERT_EQ(back.size(), world.size()) << name;
        double worst = 0.0;
        for (std::size_t i = 0; i < world.size(); ++i) worst = std::max(worst, (back.mean(i) - world.mean(i)).cast<double>().norm());
        EXPECT_LT(worst, 2e-3) << name;  // .splat and SPZ quantise
    }
}

TEST(WorldImport, EveryExportedTransformFileReadsBackToThePlacement) {
    const std::string dir = test::tempDir("world_import_transforms");
    const Transform t = Transform::fromQuaternionTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.2, 1.0, 0.3).normalized())), Eigen::Vector3d(1.5, -0.25, 3.0));
    test::writeText(dir + "/x.unity.json", document::unityTransformJson(t).dump(2));
    test::writeText(dir + "/x.matrix.txt", document::matrixText(t, "test"));
    test::writeText(dir + "/x.json", nlohmann::json{{"transform", toJson(t)}}.dump());
    for (const char* name : {"x.unity.json", "x.matrix.txt", "x.json"}) {
        const Transform back = document::readTransformFile(dir + "/" + name);
        EXPECT_LT((back.matrix() - t.matrix()).cwiseAbs().maxCoeff(), 1e-9) << name;
    }
    // Unity's own numbers are the mirrored ones (what a C# script puts in a Transform).
    const auto unity = document::unityTransformJson(t);
    EXPECT_DOUBLE_EQ(unity["position_m"][2].get<double>(), -3.0);
    // A file written before `handedness` was (only the convention sentence) is mirrored too.
    nlohmann::json old = unity;
    old.erase("handedness");
    test::writeText(dir + "/old.unity.json", old.dump());
    EXPECT_LT((document::readTransformFile(dir + "/old.unity.json").matrix() - t.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    nlohmann::json odd = unity;
    odd["handedness"] = "sideways";
    test::writeText(dir + "/odd.json", odd.dump());
    try {
        document::readTransformFile(dir + "/odd.json");
        FAIL() << "an unknown handedness was read";
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("odd.json"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("sideways"), std::string::npos) << e.what();
    }
}

TEST(WorldImport, CommandLineReadOptions) {
    MRC_REQUIRE_SHARED_DATA("meshes/tinyobjloader-cornell_box.obj");
    const std::string path = test::sharedData("meshes/tinyobjloader-cornell_box.obj");
    const io::LoadOptions o = io::loadOptionsFromText(path, {"up=+z", "units=cm"});
    EXPECT_EQ(o.up, "+z");
    EXPECT_EQ(std::get<std::string>(o.options.all().at("units")), "cm");
    try {
        io::loadOptionsFromText(path, {"colour=red"});
        FAIL() << "an unknown option was taken";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("units, up"), std::string::npos) << e.what();  // lists what it takes
    }
}
