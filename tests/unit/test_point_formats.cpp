#include "mrc/io/load.h"
#include "mrc/io/point_formats.h"
#include "mrc/util/error.h"
#include "test_helpers.h"

using namespace mrc;

namespace {

PointCloud sampleCloud() {
    PointCloud cloud;
    for (int i = 0; i < 50; ++i) {
        cloud.addPoint({0.1f * i, -0.02f * i, 1.5f + 0.001f * i});
        cloud.normals.insert(cloud.normals.end(), {0.0f, 0.6f, 0.8f});
        cloud.colors.insert(cloud.colors.end(), {std::uint8_t(i), std::uint8_t(255 - i), 7});
    }
    cloud.scalar_fields.push_back({"intensity", mrc::FloatArray(50)});
    for (int i = 0; i < 50; ++i) cloud.scalar_fields[0].values[i] = 0.25f * i;
    return cloud;
}

PointCloud loadCloud(const std::string& path) { return std::get<PointCloud>(io::load(path).data); }

}  // namespace

TEST(PointFormats, PcdRoundTripInEveryEncoding) {
    const std::string dir = test::tempDir("pcd_rt");
    const PointCloud cloud = sampleCloud();
    for (auto encoding : {io::PcdEncoding::Ascii, io::PcdEncoding::Binary, io::PcdEncoding::BinaryCompressed}) {
        const std::string path = dir + "/c.pcd";
        io::writePcd(path, cloud, encoding);
        EXPECT_EQ(io::detectImporter(path)->name(), "pcd");
        const PointCloud back = loadCloud(path);
        ASSERT_EQ(back.size(), cloud.size());
        for (std::size_t i = 0; i < cloud.positions.size(); ++i) EXPECT_FLOAT_EQ(back.positions[i], cloud.positions[i]);
        EXPECT_EQ(back.colors, cloud.colors);
        EXPECT_EQ(back.normals, cloud.normals);
        ASSERT_NE(back.findScalarField("intensity"), nullptr);
        EXPECT_EQ(back.findScalarField("intensity")->values, cloud.scalar_fields[0].values);
    }
}

TEST(PointFormats, RedwoodFragment) {
    MRC_REQUIRE_SHARED_DATA("scans/open3d-redwood-livingroom-fragment.pcd");
    const PointCloud cloud = loadCloud(test::sharedData("scans/open3d-redwood-livingroom-fragment.pcd"));
    EXPECT_EQ(cloud.size(), 113662u);
    EXPECT_TRUE(cloud.hasNormals());
    EXPECT_TRUE(cloud.hasColors());
    EXPECT_NE(cloud.findScalarField("curvature"), nullptr);
    // Open3D's test: the dominant plane is close to (-0.06, -0.10, 0.99, -1.06). Its normal is the
    // mean of the scan's normals that agree with it, a check that normals and positions decode.
    Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();
    std::size_t on_plane = 0;
    const Eigen::Vector3d n(-0.06, -0.10, 0.99);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const double distance = n.normalized().dot(cloud.position(i).cast<double>()) - 1.06 / n.norm();
        if (std::abs(distance) < 0.02) {
            ++on_plane;
            const Eigen::Vector3d ni = cloud.normal(i).cast<double>();
            mean_normal += ni.dot(n) < 0 ? -ni : ni;
        }
    }
    ASSERT_GT(on_plane, 10000u);
    EXPECT_GT(mean_normal.normalized().dot(n.normalized()), 0.98);
}

TEST(PointFormats, PclAsciiAndBinaryPcds) {
    MRC_REQUIRE_SHARED_DATA("registration/pcl-bun0.pcd");
    EXPECT_EQ(loadCloud(test::sharedData("registration/pcl-bun0.pcd")).size(), 397u);
    EXPECT_EQ(loadCloud(test::sharedData("registration/pcl-bun4.pcd")).size(), 361u);
    const PointCloud office = loadCloud(test::sharedData("registration/pcl-office1_keypoints.pcd"));
    EXPECT_EQ(office.size(), 1318u);
    EXPECT_NE(office.findScalarField("intensity"), nullptr);
    EXPECT_EQ(loadCloud(test::sharedData("registration/pcl-office2_keypoints.pcd")).size(), 1123u);
}

TEST(PointFormats, PcdBadInput) {
    const std::string dir = test::tempDir("pcd_bad");
    const std::string header = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1000000\n"
                               "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1000000\nDATA binary\n";
    test::writeText(dir + "/short.pcd", header + std::string(24, '\0'));
    EXPECT_THROW(io::load(dir + "/short.pcd"), FileError);
    test::writeText(dir + "/lzf.pcd", "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\n"
                                      "HEIGHT 1\nPOINTS 2\nDATA binary_compressed\n\x10\0\0\0\x18\0\0\0garbagegarbage!!");
    EXPECT_THROW(io::load(dir + "/lzf.pcd"), FileError);
    test::writeText(dir + "/nofields.pcd", "# .PCD v0.7\nVERSION 0.7\nFIELDS a b\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nPOINTS 0\nDATA ascii\n");
    EXPECT_THROW(io::load(dir + "/nofields.pcd"), FileError);
}

TEST(PointFormats, TextPointsWithAndWithoutHeader) {
    const std::string dir = test::tempDir("xyz");
    test::writeText(dir + "/plain.xyz", "# comment\n1 2 3\n4 5 6\n");
    EXPECT_EQ(loadCloud(dir + "/plain.xyz").size(), 2u);
    test::writeText(dir + "/colour.txt", "1 2 3 255 0 0\n4 5 6 0 128 0\n");
    EXPECT_EQ(loadCloud(dir + "/colour.txt").colors[4], 128);
    test::writeText(dir + "/named.csv", "\"X\",\"Y\",\"Z\",\"confidence\",\"R\",\"G\",\"B\"\n1,2,3,0.5,1,0,0.5\n");
    const PointCloud named = loadCloud(dir + "/named.csv");
    EXPECT_EQ(named.findScalarField("confidence")->values[0], 0.5f);
    EXPECT_EQ(named.colors[0], 255);  // 0..1 colours scaled
    EXPECT_EQ(named.colors[2], 128);
    test::writeText(dir + "/bad.xyz", "1 2 3\n4 5\n");
    try {
        io::load(dir + "/bad.xyz");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
    const PointCloud cloud = sampleCloud();
    io::save(dir + "/rt.csv", cloud);
    const PointCloud back = loadCloud(dir + "/rt.csv");
    EXPECT_EQ(back.colors, cloud.colors);
    EXPECT_EQ(back.findScalarField("intensity")->values, cloud.scalar_fields[0].values);
}

TEST(PointFormats, QuestScanUnityAxes) {
    const std::string dir = test::tempDir("quest");
    PointCloud cloud;
    cloud.addPoint({1, 2, 3});
    cloud.addPoint({-1, 0.5f, -2});
    io::writeQuestScan(dir + "/scan.bin", cloud);
    // On disk: Unity axes (z negated).
    std::ifstream in(dir + "/scan.bin", std::ios::binary);
    std::int32_t count;
    float first[3];
    in.read(reinterpret_cast<char*>(&count), 4);
    in.read(reinterpret_cast<char*>(first), 12);
    EXPECT_EQ(count, 2);
    EXPECT_EQ(first[2], -3.0f);
    const io::LoadResult loaded = io::load(dir + "/scan.bin");
    EXPECT_EQ(loaded.format, "quest-scan");
    EXPECT_EQ(std::get<PointCloud>(loaded.data).positions, cloud.positions);
    test::writeText(dir + "/cut.bin", std::string("\x05\0\0\0", 4) + std::string(20, '\0'));
    EXPECT_THROW(io::load(dir + "/cut.bin", {"quest-scan", {}}), FileError);
}

TEST(PointFormats, TransformAndTrajectoryTextIsNotTakenForPoints) {
    const std::string dir = test::tempDir("xyz_not_points");
    test::writeText(dir + "/T.txt", "# a pose\n1 0 0 0.5\n0 1 0 0\n0 0 1 2\n0 0 0 1\n");
    try {
        io::load(dir + "/T.txt");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("4x4 transform"), std::string::npos) << e.what();
    }
    test::writeText(dir + "/traj.txt", "1305031102.175304 1.3405 0.6266 1.6575 0.6574 0.6126 -0.2949 -0.3248\n");
    try {
        io::load(dir + "/traj.txt");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("TUM trajectory"), std::string::npos) << e.what();
    }
}
