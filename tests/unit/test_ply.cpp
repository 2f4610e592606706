#include "mrc/io/load.h"
#include "mrc/io/ply_formats.h"
#include "mrc/util/error.h"
#include "mrc/util/mapped_file.h"
#include <filesystem>
#include "test_helpers.h"
#include <algorithm>
#include <sstream>
#include <fstream>

#include <cstring>
#include <limits>

using namespace mrc;

namespace {

// A binary PLY with one float vertex element, properties and rows as given.
std::string binaryPly(const std::vector<std::string>& properties, const std::vector<std::vector<float>>& rows,
                      bool big_endian = false, const std::string& extra_header = "") {
    std::string text = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\n" + extra_header + "element vertex " + std::to_string(rows.size()) + "\n";
    for (const auto& p : properties) text += "property float " + p + "\n";
    text += "end_header\n";
    for (const auto& row : rows)
        for (float v : row) {
            std::uint32_t bits;
            std::memcpy(&bits, &v, 4);
            if (big_endian) bits = __builtin_bswap32(bits);
            text.append(reinterpret_cast<const char*>(&bits), 4);
        }
    return text;
}

template <typename T>
T loadAs(const std::string& path) {
    return std::get<T>(io::load(path).data);
}

}  // namespace

TEST(Ply, PointCloudRoundTripBinaryAndAscii) {
    const std::string dir = test::tempDir("ply_roundtrip");
    PointCloud cloud;
    cloud.addPoint({1.5f, -2.25f, 3.0f});
    cloud.addPoint({0.0f, 1e-3f, -7.0f});
    cloud.normals = {0, 0, 1, 0, 1, 0};
    cloud.colors = {255, 0, 10, 1, 2, 3};
    cloud.scalar_fields.push_back({"confidence", {0.5f, 0.75f}});
    for (auto encoding : {io::PlyEncodingChoice::BinaryLittleEndian, io::PlyEncodingChoice::Ascii}) {
        const std::string path = dir + "/cloud.ply";
        io::writePlyPointCloud(path, cloud, encoding);
        const PointCloud back = loadAs<PointCloud>(path);
        EXPECT_EQ(back.positions, cloud.positions);
        EXPECT_EQ(back.normals, cloud.normals);
        EXPECT_EQ(back.colors, cloud.colors);
        ASSERT_NE(back.findScalarField("confidence"), nullptr);
        EXPECT_EQ(back.findScalarField("confidence")->values, cloud.scalar_fields[0].values);
    }
}

TEST(Ply, BigEndianAndPropertyOrder) {
    const std::string path = test::tempDir("ply_be") + "/be.ply";
    test::writeText(path, binaryPly({"z", "intensity", "x", "y"}, {{3, 9, 1, 2}, {6, 8, 4, 5}}, true));
    const PointCloud cloud = loadAs<PointCloud>(path);
    ASSERT_EQ(cloud.size(), 2u);
    EXPECT_EQ(cloud.position(1), Eigen::Vector3f(4, 5, 6));
    EXPECT_EQ(cloud.findScalarField("intensity")->values[0], 9.0f);
}

TEST(Ply, ListElementsBeforeVerticesAreSkipped) {
    // A face element (variable-size records) ahead of the vertices must be walked, not assumed away.
    std::string text = "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                       "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    text += '\x03';
    const std::int32_t indices[3] = {0, 0, 0};
    text.append(reinterpret_cast<const char*>(indices), sizeof indices);
    const float xyz[3] = {7, 8, 9};
    text.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
    const std::string path = test::tempDir("ply_lists") + "/faces.ply";
    test::writeText(path, text);
    const MappedFile file(path);
    io::ReadReport report;
    const PointCloud cloud = io::readPlyPointCloud(file.bytes(), path, report);
    ASSERT_EQ(cloud.size(), 1u);
    EXPECT_EQ(cloud.position(0), Eigen::Vector3f(7, 8, 9));
}

TEST(Ply, TruncatedFileNamesTheByteOffset) {
    const std::string path = test::tempDir("ply_trunc") + "/trunc.ply";
    std::string text = binaryPly({"x", "y", "z"}, {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
    text.resize(text.size() - 5);
    test::writeText(path, text);
    try {
        io::load(path);
        FAIL() << "truncated file loaded";
    } catch (const FileError& e) {
        EXPECT_EQ(e.path(), path);
        EXPECT_TRUE(e.location().byte_offset.has_value()) << e.what();
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
}

TEST(Ply, HostileCountIsRefusedBeforeAllocating) {
    const std::string path = test::tempDir("ply_hostile") + "/huge.ply";
    test::writeText(path, "ply\nformat binary_little_endian 1.0\nelement vertex 18446744073709551615\n"
                          "property float x\nproperty float y\nproperty float z\nend_header\n0123456789");
    EXPECT_THROW(io::load(path), FileError);
    test::writeText(path, "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                          "property float z\nend_header\n1 2 3\n");
    EXPECT_THROW(io::load(path), FileError);
}

TEST(Ply, MalformedHeadersGiveLineNumbers) {
    const std::string dir = test::tempDir("ply_header");
    const std::pair<const char*, const char*> cases[] = {
        {"ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n", "end_header"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n", "line 4"},
        {"ply\nformat zip 1.0\nend_header\n", "line 2"},
        {"ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "line 3"},
        {"plyx\n", "magic"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 abc\n",
         "not a number"},
    };
    for (const auto& [text, expected] : cases) {
        const std::string path = dir + "/bad.ply";
        test::writeText(path, text);
        try {
            const MappedFile file(path);
            io::ReadReport report;
            io::readPlyPointCloud(file.bytes(), path, report);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const FileError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
    }
}

TEST(Ply, NonFinitePointsAreDroppedAndReported) {
    const std::string path = test::tempDir("ply_nan") + "/nan.ply";
    test::writeText(path, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                          "end_header\n0 0 0\nnan 1 1\n2 2 inf\n");
    const io::LoadResult result = io::load(path);
    EXPECT_EQ(std::get<PointCloud>(result.data).size(), 1u);
    ASSERT_EQ(result.report.warnings.size(), 1u);
    EXPECT_NE(result.report.warnings[0].text().find("dropped 2 points"), std::string::npos) << result.report.warnings[0];
    EXPECT_NE(result.report.warnings[0].text().find("vertex 1"), std::string::npos);
}

namespace {

std::vector<std::string> inriaProperties(int rest) {
    std::vector<std::string> p = {"x", "y", "z", "nx", "ny", "nz", "f_dc_0", "f_dc_1", "f_dc_2"};
    for (int j = 0; j < rest; ++j) p.push_back("f_rest_" + std::to_string(j));
    for (const char* name : {"opacity", "scale_0", "scale_1", "scale_2", "rot_0", "rot_1", "rot_2", "rot_3"}) p.push_back(name);
    return p;
}

}  // namespace

TEST(PlyGaussians, RestCoefficientsAreChannelMajorInTheFile) {
    std::vector<float> row = {1, 2, 3, 0, 0, 0, 0.1f, 0.2f, 0.3f};
    for (int j = 0; j < 9; ++j) row.push_back(100.0f + j);  // f_rest_j
    row.insert(row.end(), {0.5f, -4, -5, -6, 2, 0, 0, 0});
    const std::string path = test::tempDir("ply_gs") + "/sh1.ply";
    test::writeText(path, binaryPly(inriaProperties(9), {row}));
    const GaussianCloud g = loadAs<GaussianCloud>(path);
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g.sh_degree, 1);
    // f_rest[c * 3 + k]: red k=0..2 are f_rest_0..2, green f_rest_3..5, blue f_rest_6..8.
    EXPECT_EQ(g.shRest(0, 0, 0), 100.0f);
    EXPECT_EQ(g.shRest(0, 2, 0), 102.0f);
    EXPECT_EQ(g.shRest(0, 0, 1), 103.0f);
    EXPECT_EQ(g.shRest(0, 1, 2), 107.0f);
    EXPECT_EQ(g.rotations[0], 1.0f);  // (2,0,0,0) normalised
    EXPECT_EQ(g.log_scales[2], -6.0f);
    EXPECT_EQ(g.convention, AxisConvention::RDF);
}

TEST(PlyGaussians, WriterRoundTripAtEveryDegree) {
    for (int degree = 0; degree <= 3; ++degree) {
        GaussianCloud g;
        g.resize(5, degree);
        for (std::size_t i = 0; i < g.means.size(); ++i) g.means[i] = 0.1f * static_cast<float>(i);
        for (std::size_t i = 0; i < g.sh_rest.size(); ++i) g.sh_rest[i] = 0.01f * static_cast<float>(i);
        for (std::size_t i = 0; i < g.size(); ++i) {
            g.rotations[4 * i] = 1.0f;
            g.opacity_logits[i] = static_cast<float>(i) - 2.0f;
            g.log_scales[3 * i] = -static_cast<float>(i);
        }
        g.comments = {"antialiased"};
        const std::string path = test::tempDir("ply_gs_rt") + "/g.ply";
        io::writePlyGaussians(path, g);
        const GaussianCloud back = loadAs<GaussianCloud>(path);
        EXPECT_EQ(back.sh_degree, degree);
        EXPECT_EQ(back.means, g.means);
        EXPECT_EQ(back.sh_rest, g.sh_rest);
        EXPECT_EQ(back.opacity_logits, g.opacity_logits);
        EXPECT_EQ(back.log_scales, g.log_scales);
        EXPECT_TRUE(back.antialiased);
        if (degree == 3) {
            const MappedFile file(path);
            const ply::Header header = ply::parseHeader(file.bytes(), path);
            EXPECT_EQ(header.elements[0].properties.size(), 62u);  // the INRIA layout
        }
    }
}

TEST(PlyGaussians, NerfstudioRgbSurfelsAndRepairs) {
    const std::string text =
        "ply\nformat ascii 1.0\ncomment Vertical Axis: z\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nproperty float opacity\n"
        "property float scale_0\nproperty float scale_1\nproperty float rot_0\nproperty float rot_1\nproperty float rot_2\n"
        "property float rot_3\nend_header\n"
        "0 0 0 255 128 0 1 -3 -4 1 0 0 0\n"
        "1 1 1 10 10 10 1 -3 -4 0 0 0 0\n"
        "2 2 2 10 10 10 nan -3 -4 1 0 0 0\n";
    const std::string path = test::tempDir("ply_ns") + "/ns.ply";
    test::writeText(path, text);
    const io::LoadResult result = io::load(path);
    const auto& g = std::get<GaussianCloud>(result.data);
    ASSERT_EQ(g.size(), 2u);
    EXPECT_TRUE(g.surfels);
    EXPECT_NEAR(g.dcColor(0).x(), 1.0f, 1e-6);
    EXPECT_NEAR(g.dcColor(0).y(), 128.0f / 255.0f, 1e-6);
    EXPECT_NEAR(g.anisotropy(0), std::exp(-1.0f), 1e-6);
    EXPECT_EQ(g.rotations[4], 1.0f);  // the zero quaternion of splat 1 became identity
    ASSERT_EQ(result.report.warnings.size(), 2u);
    EXPECT_EQ(g.comments.size(), 1u);
}

TEST(PlyGaussians, LargeBinaryFileIsCheckedSliceBySlice) {
    // Enough splats for the parallel reader (its values are checked per slice of records): a NaN
    // in the last SH coefficient of one splat, a zero quaternion in another, far apart.
    constexpr std::size_t kSplats = 70'000, kNaN = 61'234, kZeroRotation = 40'001;
    const std::vector<std::string> props = inriaProperties(45);
    std::vector<std::vector<float>> rows(kSplats, std::vector<float>(props.size(), 0.0f));
    for (std::size_t i = 0; i < kSplats; ++i) {
        rows[i][0] = static_cast<float>(i);
        rows[i][9 + 44] = 0.25f;                     // f_rest_44: the model's last coefficient, blue
        rows[i][props.size() - 4] = 2.0f;            // rot_0 (w), normalised to 1 on load
    }
    rows[kNaN][9 + 44] = std::numeric_limits<float>::quiet_NaN();
    rows[kZeroRotation][props.size() - 4] = 0.0f;
    const std::string path = test::tempDir("ply_slices") + "/large.ply";
    test::writeText(path, binaryPly(props, rows));
    const io::LoadResult result = io::load(path);
    const auto& g = std::get<GaussianCloud>(result.data);
    ASSERT_EQ(g.size(), kSplats - 1);
    EXPECT_EQ(g.means[3 * kNaN], static_cast<float>(kNaN + 1));  // the NaN splat is gone
    EXPECT_EQ(g.sh_rest[g.sh_rest.size() - 1], 0.25f);
    for (std::size_t i = 0; i < g.size(); ++i) ASSERT_EQ(g.rotations[4 * i], 1.0f) << "splat " << i;
    ASSERT_EQ(result.report.warnings.size(), 2u);
    EXPECT_NE(result.report.warnings[0].text().find("splat 61234: dropped 1"), std::string::npos) << result.report.warnings[0];
    EXPECT_NE(result.report.warnings[1].text().find("splat 40001: 1 splats had a zero rotation"), std::string::npos)
        << result.report.warnings[1];
    // 17 MB: io::load read it in three 8 MiB chunks; the same bytes through the mapping agree.
    const MappedFile file(path);
    io::ReadReport span_report;
    const GaussianCloud mapped = io::readPlyGaussians(file.bytes(), path, span_report);
    EXPECT_EQ(mapped.means, g.means);
    EXPECT_EQ(mapped.sh_rest, g.sh_rest);
    EXPECT_EQ(mapped.rotations, g.rotations);
    EXPECT_EQ(span_report.warnings, result.report.warnings);
    for (std::size_t i = 0; i + 1 < g.size(); ++i) ASSERT_LT(g.means[3 * i], g.means[3 * (i + 1)]) << "splat " << i;
}

TEST(MappedFile, ReadAtCopiesTheFileAndNamesAShorterFile) {
    const std::string path = test::tempDir("mapped_read_at") + "/bytes.bin";
    std::string content(100000, '\0');
    for (std::size_t i = 0; i < content.size(); ++i) content[i] = static_cast<char>(i * 7);
    test::writeText(path, content);
    const MappedFile file(path);
    std::vector<std::uint8_t> out(5000);
    file.readAt(90000, out.data(), out.size());
    EXPECT_EQ(0, std::memcmp(out.data(), content.data() + 90000, out.size()));
    EXPECT_THROW(file.readAt(99000, out.data(), out.size()), FileError);  // past the end
    std::filesystem::resize_file(path, 50000);
    try {
        file.readAt(60000, out.data(), out.size());
        ADD_FAILURE() << "no error for a file that became shorter";
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("became shorter"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("60000"), std::string::npos) << e.what();
    }
}

TEST(PlyGaussians, NonFiniteRestCoefficientIsFoundAtEveryDegree) {
    // The reader reports the SH block's finiteness as it transposes it (SSE groups of four at SH
    // degree 2 and 3, plain code at degree 1); a NaN or infinity anywhere in it must still drop
    // its splat.
    for (const int rest : {9, 24, 45}) {
        for (const int bad : {0, rest - 1}) {
            const std::vector<std::string> props = inriaProperties(rest);
            std::vector<std::vector<float>> rows(3, std::vector<float>(props.size(), 0.0f));
            for (std::size_t i = 0; i < rows.size(); ++i) {
                rows[i][0] = static_cast<float>(i);
                rows[i][props.size() - 4] = 1.0f;  // rot_0
            }
            rows[1][9 + static_cast<std::size_t>(bad)] = bad ? std::numeric_limits<float>::infinity() : std::nanf("");
            const std::string path = test::tempDir("ply_rest_nan") + "/g" + std::to_string(rest) + "_" + std::to_string(bad) + ".ply";
            test::writeText(path, binaryPly(props, rows));
            const io::LoadResult result = io::load(path);
            const auto& g = std::get<GaussianCloud>(result.data);
            ASSERT_EQ(g.size(), 2u) << rest << " f_rest, bad f_rest_" << bad;
            EXPECT_EQ(g.means[3], 2.0f);
            ASSERT_EQ(result.report.warnings.size(), 1u);
            EXPECT_NE(result.report.warnings[0].text().find("splat 1: dropped 1"), std::string::npos) << result.report.warnings[0];
        }
    }
}

TEST(PlyGaussians, BadRestCountIsAnError) {
    std::vector<std::string> props = inriaProperties(9);
    props.erase(std::find(props.begin(), props.end(), "f_rest_8"));
    const std::string path = test::tempDir("ply_rest") + "/rest.ply";
    test::writeText(path, binaryPly(props, {std::vector<float>(props.size(), 0.0f)}));
    EXPECT_THROW(io::load(path), FileError);
}

TEST(PlyGaussians, SharedSplatapultFile) {
    MRC_REQUIRE_SHARED_DATA("gaussians/splatapult-test.ply");
    const std::string path = test::sharedData("gaussians/splatapult-test.ply");
    const io::LoadResult result = io::load(path);
    ASSERT_TRUE(std::holds_alternative<GaussianCloud>(result.data));
    const auto& g = std::get<GaussianCloud>(result.data);
    EXPECT_EQ(g.size(), 16u);
    EXPECT_EQ(g.sh_degree, 3);
    // Every value as the file's own floats say, read here from its bytes by property name (the
    // file's rotations are unit already, so sanitising must leave them as stored, in w x y z order).
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const std::size_t body = bytes.find("end_header\n") + 11;
    std::vector<std::string> names;
    std::istringstream header(bytes.substr(0, body));
    for (std::string line; std::getline(header, line);)
        if (line.rfind("property float ", 0) == 0) names.push_back(line.substr(15));
    ASSERT_EQ(names.size(), 62u);
    ASSERT_EQ(body + 16 * 62 * 4, bytes.size());
    auto raw = [&](std::size_t splat, const std::string& name) {
        const auto column = static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
        float v;
        std::memcpy(&v, bytes.data() + body + 4 * (62 * splat + column), 4);
        return v;
    };
    for (std::size_t i = 0; i < g.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(g.means[3 * i + k], raw(i, std::string(1, "xyz"[k]))) << i;
            EXPECT_EQ(g.log_scales[3 * i + k], raw(i, "scale_" + std::to_string(k))) << i;
            EXPECT_EQ(g.sh_dc[3 * i + k], raw(i, "f_dc_" + std::to_string(k))) << i;
        }
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(g.rotations[4 * i + k], raw(i, "rot_" + std::to_string(k)), 1e-6f) << i;
        EXPECT_EQ(g.opacity_logits[i], raw(i, "opacity")) << i;
        // f_rest is channel-major in the file (all R, then G, then B); the model interleaves RGB.
        EXPECT_EQ(g.shRest(i, 4, 1), raw(i, "f_rest_" + std::to_string(15 + 4))) << i;
        EXPECT_EQ(g.shRest(i, 14, 2), raw(i, "f_rest_44")) << i;
    }
    // Round trip through the writer keeps every value.
    const std::string copy = test::tempDir("ply_splatapult") + "/copy.ply";
    io::save(copy, result.data);
    const GaussianCloud back = std::get<GaussianCloud>(io::load(copy).data);
    EXPECT_EQ(back.sh_rest, g.sh_rest);
    EXPECT_EQ(back.means, g.means);
}

TEST(PlyPointCloud, SharedSmallGicpPair) {
    MRC_REQUIRE_SHARED_DATA("registration/smallgicp-source.ply");
    const io::LoadResult result = io::load(test::sharedData("registration/smallgicp-source.ply"));
    ASSERT_TRUE(std::holds_alternative<PointCloud>(result.data));
    EXPECT_EQ(std::get<PointCloud>(result.data).size(), 69792u);  // the file's vertex count
}
