#include "mrc/io/load.h"
#include "mrc/io/splat_formats.h"
#include "mrc/util/error.h"
#include "mrc/util/atomic_file.h"
#include "mrc/io/compression.h"
#include "mrc/util/bytes.h"
#include "mrc/util/mapped_file.h"
#include "test_helpers.h"
#include "mrc/ann/kdtree.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cstdio>

using namespace mrc;

namespace {

GaussianCloud loadSplats(const std::string& path, const io::LoadOptions& options = {}) {
    io::LoadResult result = io::load(path, options);
    EXPECT_TRUE(std::holds_alternative<GaussianCloud>(result.data)) << path;
    return std::get<GaussianCloud>(std::move(result.data));
}

// The angle between two splats' orientations in degrees, as the rotation that takes one set of
// principal axes to the other (the quaternion's sign does not matter).
double orientationAngleDeg(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) {
    // In double, and from the sine of the half angle: acos near 1 loses float's precision (0.03°).
    const Eigen::Quaterniond qa = a.cast<double>().normalized(), qb = b.cast<double>().normalized();
    const Eigen::Quaterniond d = qa.conjugate() * qb;
    return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w())) * 180.0 / M_PI;
}

// Two decodings of the same splats agree within the coarser format's quantisation. Orientation:
// the angle between the quaternions, for splats whose axes are distinct (an isotropic splat's
// quaternion is arbitrary); .splat's 8-bit components quantise it to about 1°, SPZ's to 0.2°.
void expectSameSplats(const GaussianCloud& a, const GaussianCloud& b, const std::string& what, float position_tol = 2e-3f,
                      float log_scale_tol = 0.07f, float colour_tol = 0.02f, float alpha_tol = 0.01f,
                      double rotation_tol_deg = 1.0) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_LT((a.mean(i) - b.mean(i)).norm(), position_tol) << what << " splat " << i;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.log_scales[3 * i + k], b.log_scales[3 * i + k], log_scale_tol) << what;
        EXPECT_LT((a.dcColor(i) - b.dcColor(i)).cwiseAbs().maxCoeff(), colour_tol) << what << " splat " << i;
        EXPECT_NEAR(a.alpha(i), b.alpha(i), alpha_tol) << what << " splat " << i;
        const Eigen::Vector3f scales = a.sigma(i);
        std::array<float, 3> sorted = {scales[0], scales[1], scales[2]};
        std::sort(sorted.begin(), sorted.end());
        if (sorted[1] > 1.2f * sorted[0] && sorted[2] > 1.2f * sorted[1]) {
            EXPECT_LT(orientationAngleDeg(a.rotation(i), b.rotation(i)), rotation_tol_deg) << what << " splat " << i;
        }
    }
}

GaussianCloud syntheticCloud(std::size_t n, int degree) {
    GaussianCloud g;
    g.resize(n, degree);
    for (std::size_t i = 0; i < n; ++i) {
        const float t = static_cast<float>(i) / static_cast<float>(n);
        g.means[3 * i] = -2.0f + 4.0f * t;
        g.means[3 * i + 1] = 1.5f * std::sin(7.0f * t);
        g.means[3 * i + 2] = 0.3f;
        g.log_scales[3 * i] = -3.0f - t;
        g.log_scales[3 * i + 1] = -4.0f;
        g.log_scales[3 * i + 2] = -6.0f + t;
        const Eigen::Quaternionf q(Eigen::AngleAxisf(6.0f * t, Eigen::Vector3f(1, 2, 3).normalized()));
        g.rotations[4 * i] = q.w();
        g.rotations[4 * i + 1] = q.x();
        g.rotations[4 * i + 2] = q.y();
        g.rotations[4 * i + 3] = q.z();
        g.opacity_logits[i] = -2.0f + 4.0f * t;
        for (int k = 0; k < 3; ++k) g.sh_dc[3 * i + k] = -1.0f + t + 0.3f * static_cast<float>(k);
        for (std::size_t k = 0; k < g.sh_rest.size() / n; ++k)
            g.sh_rest[i * (g.sh_rest.size() / n) + k] = 0.4f * std::sin(static_cast<float>(i + 3 * k));
    }
    g.convention = AxisConvention::RDF;
    return g;
}

}  // namespace

TEST(SplatFormats, FixtureSetAgreesAcrossFormats) {
    MRC_REQUIRE_SHARED_DATA("gaussians/fixtures-minimal.splat");
    const GaussianCloud reference = loadSplats(test::sharedData("gaussians/fixtures-minimal.splat"));
    ASSERT_EQ(reference.size(), 4u);
    for (const char* name : {"fixtures-minimal-v3.spz", "fixtures-minimal-v4.spz", "fixtures-minimal.ksplat"}) {
        const GaussianCloud other = loadSplats(test::sharedData(std::string("gaussians/") + name));
        EXPECT_EQ(other.convention, AxisConvention::RDF) << name;
        expectSameSplats(reference, other, name);
    }
    // The version-2 fixtures' generator (splat-transform's create-fixtures.mjs) wrote the linear
    // colour byte where SPZ stores dc * 0.15 + 0.5; decoded by the specification, the colour is
    // 0.5 + C0 * (byte / 255 - 0.5) / 0.15 of that byte. Everything else matches.
    for (const char* name : {"fixtures-minimal-raw.spz", "fixtures-minimal-v2.spz"}) {
        const GaussianCloud other = loadSplats(test::sharedData(std::string("gaussians/") + name));
        GaussianCloud expected = reference;
        for (std::size_t i = 0; i < expected.sh_dc.size(); ++i) {
            const float byte = std::round((0.5f + kShC0 * reference.sh_dc[i]) * 255.0f);
            expected.sh_dc[i] = (byte / 255.0f - 0.5f) / 0.15f;
        }
        expectSameSplats(expected, other, name);
    }
}

TEST(SplatFormats, BikerSpzVersion4) {
    MRC_REQUIRE_SHARED_DATA("gaussians/biker.spz");
    const std::string path = test::sharedData("gaussians/biker.spz");
    EXPECT_EQ(io::detectImporter(path)->name(), "spz");
    const io::LoadResult result = io::load(path);
    const auto& g = std::get<GaussianCloud>(result.data);
    EXPECT_EQ(g.size(), 152746u);
    EXPECT_EQ(g.sh_degree, 0);
    EXPECT_TRUE(result.report.warnings.empty());
    // Version 4 is RUB by specification; in RDF the scene hangs below y = 0 (y points down).
    float max_y = -1e9f;
    for (std::size_t i = 0; i < g.size(); ++i) max_y = std::max(max_y, g.means[3 * i + 1]);
    EXPECT_LE(max_y, 1e-3f);
    // Told the file is RDF, nothing is flipped.
    io::LoadOptions as_rdf;
    as_rdf.options.set("axes", std::string("RDF"));
    const GaussianCloud unflipped = loadSplats(path, as_rdf);
    EXPECT_FLOAT_EQ(unflipped.means[1], -g.means[1]);
}

TEST(SplatFormats, GuitarCompressedPly) {
    MRC_REQUIRE_SHARED_DATA("gaussians/guitar.compressed.ply");
    const GaussianCloud g = loadSplats(test::sharedData("gaussians/guitar.compressed.ply"));
    EXPECT_EQ(g.size(), 90854u);
    EXPECT_EQ(g.sh_degree, 0);
    // Decoded again here from the file's own bytes, after PlayCanvas's format description: per
    // chunk of 256 splats 18 floats (position, log-scale and colour ranges), per splat four uint32:
    // position and log-scale 11/10/11 bits, rotation 2 bits naming the largest of (rot_0..rot_3) =
    // (w, x, y, z) and 10 bits for each other one in ±sqrt(1/2), colour RGBA 8 bits each.
    const MappedFile file(test::sharedData("gaussians/guitar.compressed.ply"));
    const std::string_view text(reinterpret_cast<const char*>(file.data()), std::min<std::size_t>(file.size(), 4096));
    const std::size_t body = text.find("end_header\n") + 11;
    ASSERT_NE(body, std::string_view::npos + 11);
    const auto* chunks = reinterpret_cast<const float*>(file.data() + body);
    const auto* packed = reinterpret_cast<const std::uint32_t*>(file.data() + body + 355 * 18 * 4);
    ASSERT_EQ(body + 355 * 18 * 4 + 90854 * 16, file.size());
    const auto field = [](std::uint32_t v, int shift, int bits) { return static_cast<double>((v >> shift) & ((1u << bits) - 1)) / ((1u << bits) - 1); };
    for (const std::size_t i : {std::size_t(0), std::size_t(255), std::size_t(256), std::size_t(45000), std::size_t(90853)}) {
        const float* c = chunks + 18 * (i / 256);
        const std::uint32_t* w = packed + 4 * i;
        const double px[3] = {field(w[0], 21, 11), field(w[0], 11, 10), field(w[0], 0, 11)};
        const double sx[3] = {field(w[2], 21, 11), field(w[2], 11, 10), field(w[2], 0, 11)};
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(g.means[3 * i + k], c[k] + (c[3 + k] - c[k]) * px[k], 1e-5) << "splat " << i << " axis " << k;
            EXPECT_NEAR(g.log_scales[3 * i + k], c[6 + k] + (c[9 + k] - c[6 + k]) * sx[k], 1e-5) << "splat " << i;
            const double colour = c[12 + k] + (c[15 + k] - c[12 + k]) * field(w[3], 24 - 8 * k, 8);
            EXPECT_NEAR(g.dcColor(i)[k], colour, 1e-4) << "splat " << i;
        }
        EXPECT_NEAR(g.alpha(i), field(w[3], 0, 8), 2e-3) << "splat " << i;
        const double r = std::sqrt(2.0);  // each stored component spans ±1/sqrt(2)
        const double q3[3] = {(field(w[1], 20, 10) - 0.5) * r, (field(w[1], 10, 10) - 0.5) * r, (field(w[1], 0, 10) - 0.5) * r};
        const double largest = std::sqrt(std::max(0.0, 1.0 - q3[0] * q3[0] - q3[1] * q3[1] - q3[2] * q3[2]));
        double wxyz[4];
        for (int k = 0, j = 0; k < 4; ++k) wxyz[k] = k == static_cast<int>(w[1] >> 30) ? largest : q3[j++];
        const Eigen::Quaternionf expected(static_cast<float>(wxyz[0]), static_cast<float>(wxyz[1]), static_cast<float>(wxyz[2]),
                                          static_cast<float>(wxyz[3]));
        EXPECT_LT(orientationAngleDeg(g.rotation(i), expected), 0.05) << "splat " << i;
    }
    // The rotations seen in the geometry, independent of any decoder: the guitar's flat splats lie
    // in its surface, so a flat splat's thinnest axis follows the normal of its neighbours' centres
    // (random axes would agree 0.5 on the median).
    auto thinAxisAgreement = [&]() {
        PointCloud centres;
        for (std::size_t i = 0; i < g.size(); ++i) centres.addPoint(g.mean(i));
        const ann::KdTree3 tree(centres.positions);
        std::vector<double> agreement;
        std::vector<int> nn;
        std::vector<float> d2;
        for (std::size_t i = 0; i < g.size(); i += 97) {
            const Eigen::Vector3f s = g.sigma(i);
            int thin = 0;
            s.minCoeff(&thin);
            if (s[thin] * 4.0f > std::min({s[(thin + 1) % 3], s[(thin + 2) % 3]})) continue;  // not flat
            tree.knn(&centres.positions[3 * i], 16, nn, d2);
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (int j : nn) mean += centres.position(static_cast<std::size_t>(j)).cast<double>() / static_cast<double>(nn.size());
            Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
            for (int j : nn) {
                const Eigen::Vector3d e = centres.position(static_cast<std::size_t>(j)).cast<double>() - mean;
                cov += e * e.transpose();
            }
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
            if (eigen.eigenvalues()[0] > 0.05 * eigen.eigenvalues()[1]) continue;  // neighbours not on a plane
            const float* q = &g.rotations[4 * i];
            const Eigen::Quaternionf rotation(q[0], q[1], q[2], q[3]);
            const Eigen::Vector3d axis = rotation.normalized().toRotationMatrix().col(thin).cast<double>();
            agreement.push_back(std::abs(axis.dot(eigen.eigenvectors().col(0))));
        }
        std::sort(agreement.begin(), agreement.end());
        return agreement.empty() ? 0.0 : agreement[agreement.size() / 2];
    };
    const double agreement = thinAxisAgreement();
    std::printf("guitar: median |thin axis . surface normal| %.3f\n", agreement);
    EXPECT_GT(agreement, 0.9);
}

TEST(SplatFormats, RoundTripThroughEveryWriter) {
    const std::string dir = test::tempDir("splat_roundtrip");
    const GaussianCloud original = syntheticCloud(300, 3);
    const std::pair<const char*, std::int64_t> writers[] = {{"g.ply", 0}, {"g3.spz", 3}, {"g4.spz", 4}, {"g.splat", 0}};
    for (const auto& [name, version] : writers) {
        const std::string path = dir + "/" + name;
        plugin::ParameterValues options;
        if (version) options.set("version", version);
        io::save(path, original, {}, options);
        const GaussianCloud back = loadSplats(path);
        // Rotation quantisation: none in PLY, 8 bits a component in SPZ 3 (smallest three in SPZ 4), 8 in .splat.
        const std::string file(name);
        const double rotation_tol_deg = file == "g.ply" ? 0.01 : file == "g.splat" ? 1.5 : file == "g4.spz" ? 0.3 : 1.0;
        expectSameSplats(original, back, name, 1e-3f, 0.07f, 0.01f, 0.004f, rotation_tol_deg);
        if (std::string(name) == "g.splat") {
            EXPECT_EQ(back.sh_degree, 0);
        } else {
            ASSERT_EQ(back.sh_degree, 3) << name;
            for (std::size_t k = 0; k < original.sh_rest.size(); ++k)
                ASSERT_NEAR(back.sh_rest[k], original.sh_rest[k], std::string(name) == "g.ply" ? 0.0f : 1.0f / 128.0f)
                    << name << " SH value " << k;
        }
    }
}

TEST(SplatFormats, AxisFlipIsAnInvolutionAndKeepsTheCovarianceConsistent) {
    GaussianCloud g = syntheticCloud(5, 3);
    const GaussianCloud original = g;
    flipRdfRub(g);
    EXPECT_EQ(g.convention, AxisConvention::RUB);
    // The covariance transforms as S Σ S.
    const Eigen::Matrix3f S = Eigen::Vector3f(1, -1, -1).asDiagonal();
    EXPECT_TRUE(g.covariance(2).isApprox(S * original.covariance(2) * S, 1e-5f));
    flipRdfRub(g);
    EXPECT_EQ(g.means, original.means);
    EXPECT_EQ(g.sh_rest, original.sh_rest);
}

TEST(SplatFormats, HostileAndTruncatedSpz) {
    const std::string dir = test::tempDir("spz_bad");
    const GaussianCloud g = syntheticCloud(50, 1);
    io::writeSpz(dir + "/good.spz", g);
    std::vector<std::uint8_t> bytes;
    {
        const MappedFile file(dir + "/good.spz");
        bytes.assign(file.data(), file.data() + file.size());
    }
    auto expectError = [&](std::vector<std::uint8_t> data, const std::string& needle) {
        writeFileAtomically(dir + "/bad.spz", data);
        try {
            io::load(dir + "/bad.spz");
            ADD_FAILURE() << "accepted, expected: " << needle;
        } catch (const FileError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    auto truncated = bytes;
    truncated.resize(bytes.size() - 10);
    expectError(truncated, "truncated");
    auto huge = bytes;
    const std::uint32_t count = 0xfffffff0u;
    std::memcpy(huge.data() + 8, &count, 4);
    expectError(huge, "more than a");
    auto corrupt = bytes;
    for (std::size_t i = bytes.size() - 30; i < bytes.size() - 5; ++i) corrupt[i] ^= 0x5a;
    expectError(corrupt, "ZSTD");
    auto bad_toc = bytes;
    const std::uint32_t offset = 1u << 30;
    std::memcpy(bad_toc.data() + 16, &offset, 4);
    expectError(bad_toc, "TOC offset");

    // A gzip payload whose header claims few splats but which inflates far beyond: bounded.
    io::writeSpz(dir + "/v3.spz", g, {3, 12});
    const MappedFile v3(dir + "/v3.spz");
    std::vector<std::uint8_t> payload = io::gunzip({v3.data(), v3.size()}, 1 << 20, dir + "/v3.spz");
    payload.resize(payload.size() + (8u << 20), 0);  // 8 MiB of zeros after the data
    expectError(io::gzip(payload), "decompression bomb");
    auto cut = io::gzip(std::vector<std::uint8_t>(payload.begin(), payload.begin() + 40));
    expectError(cut, "truncated");
}

TEST(SplatFormats, SplatFileSizeMustBeWholeRecords) {
    const std::string path = test::tempDir("splat_size") + "/odd.splat";
    test::writeText(path, std::string(33, '\0'));
    EXPECT_THROW(io::load(path), FileError);
}

namespace {

template <typename T>
void put(std::vector<std::uint8_t>& bytes, std::size_t at, T value) {
    if (bytes.size() < at + sizeof(T)) bytes.resize(at + sizeof(T), 0);
    std::memcpy(bytes.data() + at, &value, sizeof(T));
}
template <typename T>
void append(std::vector<std::uint8_t>& bytes, T value) {
    put(bytes, bytes.size(), value);
}

// A .ksplat of one section and one partial bucket, after GaussianSplats3D's SplatBuffer layout:
// a 4096-byte main header (version 0.1, section count at 4, splat count at 16, compression level
// at 20, SH range at 36), a 1024-byte section header (count, capacity, bucket size, bucket count,
// bucket block size, bucket storage bytes, quantisation range at 24, full and partial bucket
// counts at 32 and 36, SH degree at 40), then the partial buckets' sizes, the bucket centres and
// the records: centre 3 x uint16 relative to its bucket, scale 3 x half (linear σ), rotation 4 x
// half (w, x, y, z), colour RGBA bytes, then SH band 1 as half (level 1) or bytes over the SH
// range (level 2), R, G, B three each.
std::vector<std::uint8_t> ksplat(std::uint16_t level) {
    std::vector<std::uint8_t> file(4096 + 1024, 0);
    put<std::uint8_t>(file, 0, 0);
    put<std::uint8_t>(file, 1, 1);
    put<std::uint32_t>(file, 4, 1);
    put<std::uint32_t>(file, 16, 2);
    put<std::uint16_t>(file, 20, level);
    put<float>(file, 36, -2.0f);
    put<float>(file, 40, 2.0f);
    const std::size_t s = 4096;
    put<std::uint32_t>(file, s + 0, 2);     // splats
    put<std::uint32_t>(file, s + 4, 2);     // capacity
    put<std::uint32_t>(file, s + 8, 256);   // bucket size
    put<std::uint32_t>(file, s + 12, 1);    // bucket count
    put<float>(file, s + 16, 4.0f);         // bucket block size: ±2 m about the centre
    put<std::uint16_t>(file, s + 20, 12);   // bucket storage: its centre
    put<std::uint32_t>(file, s + 24, 1000); // quantisation range
    put<std::uint32_t>(file, s + 32, 0);    // full buckets
    put<std::uint32_t>(file, s + 36, 1);    // partial buckets
    put<std::uint16_t>(file, s + 40, 1);    // SH degree
    append<std::uint32_t>(file, 2);         // the partial bucket holds both
    for (float c : {10.0f, -1.0f, 0.5f}) append<float>(file, c);
    // Splat 0 at the centre + (500 - 1000) · 2/1000 = centre - 1 on x; splat 1 at + (1250 - 1000) · 0.002.
    const std::uint16_t q[2][3] = {{500, 1000, 1000}, {1250, 750, 1500}};
    const float scales[2][3] = {{0.5f, 0.25f, 0.0625f}, {1.0f, 0.03125f, 0.5f}};
    const float rotations[2][4] = {{1.0f, 0.0f, 0.0f, 0.0f}, {0.5f, 0.5f, 0.5f, 0.5f}};
    for (int i = 0; i < 2; ++i) {
        for (int k = 0; k < 3; ++k) append<std::uint16_t>(file, q[i][k]);
        for (int k = 0; k < 3; ++k) append<std::uint16_t>(file, floatToHalf(scales[i][k]));
        for (int k = 0; k < 4; ++k) append<std::uint16_t>(file, floatToHalf(rotations[i][k]));
        for (std::uint8_t c : {std::uint8_t(255), std::uint8_t(128), std::uint8_t(0), std::uint8_t(204)}) append<std::uint8_t>(file, c);
        for (int j = 0; j < 9; ++j) {
            const float value = j == 0 ? 1.5f : j == 4 ? -2.0f : j == 8 ? 0.5f : 0.0f;  // R1, G2, B3
            if (level == 1) append<std::uint16_t>(file, floatToHalf(value));
            else append<std::uint8_t>(file, static_cast<std::uint8_t>(std::lround((value + 2.0f) / 4.0f * 255.0f)));
        }
    }
    return file;
}

}  // namespace

TEST(SplatFormats, KsplatCompressionLevelsOneAndTwo) {
    const std::string dir = test::tempDir("ksplat_levels");
    for (const std::uint16_t level : {std::uint16_t(1), std::uint16_t(2)}) {
        const std::string path = dir + "/level" + std::to_string(level) + ".ksplat";
        writeFileAtomically(path, ksplat(level));
        const GaussianCloud g = loadSplats(path);
        ASSERT_EQ(g.size(), 2u) << level;
        EXPECT_EQ(g.sh_degree, 1);
        const float expected_means[2][3] = {{9.0f, -1.0f, 0.5f}, {10.5f, -1.5f, 1.5f}};
        const float scales[2][3] = {{0.5f, 0.25f, 0.0625f}, {1.0f, 0.03125f, 0.5f}};
        for (int i = 0; i < 2; ++i) {
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(g.means[3 * i + k], expected_means[i][k], 1e-5f) << "level " << level << " splat " << i;
                EXPECT_NEAR(g.sigma(i)[k], scales[i][k], 1e-6f);
            }
            EXPECT_NEAR(g.dcColor(i)[0], 1.0f, 1e-5f);
            EXPECT_NEAR(g.dcColor(i)[1], 128.0f / 255.0f, 1e-5f);
            EXPECT_NEAR(g.dcColor(i)[2], 0.0f, 1e-5f);
            EXPECT_NEAR(g.alpha(i), 0.8f, 1e-5f);
            // Band 1: R's first, G's second, B's third coefficient (level 2 quantises to 4/255).
            const float tol = level == 1 ? 1e-6f : 2.0f / 255.0f * 2.0f;
            EXPECT_NEAR(g.shRest(i, 0, 0), 1.5f, tol);
            EXPECT_NEAR(g.shRest(i, 1, 1), -2.0f, tol);
            EXPECT_NEAR(g.shRest(i, 2, 2), 0.5f, tol);
            EXPECT_NEAR(g.shRest(i, 1, 0), 0.0f, tol);
        }
        EXPECT_LT(orientationAngleDeg(g.rotation(0), Eigen::Quaternionf::Identity()), 1e-4);
        EXPECT_LT(orientationAngleDeg(g.rotation(1), Eigen::Quaternionf(0.5f, 0.5f, 0.5f, 0.5f)), 1e-4);
    }
    // A bucket table that claims more full buckets than the splats fill is refused, naming the section.
    std::vector<std::uint8_t> bad = ksplat(1);
    put<std::uint32_t>(bad, 4096 + 32, 1);
    writeFileAtomically(dir + "/bad.ksplat", bad);
    try {
        io::load(dir + "/bad.ksplat");
        ADD_FAILURE() << "an inconsistent bucket table was read";
    } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("bucket table"), std::string::npos) << e.what();
    }
}

// SPZ version 1: positions as half floats (versions 2-3 store 24-bit fixed point), rotations as
// three signed bytes x, y, z with w = sqrt(1 - x² - y² - z²), RDF axes like version 2.
TEST(SplatFormats, SpzVersionOne) {
    std::vector<std::uint8_t> payload;
    append<std::uint32_t>(payload, 0x5053474e);  // "NGSP"
    append<std::uint32_t>(payload, 1);
    append<std::uint32_t>(payload, 2);
    append<std::uint8_t>(payload, 0);  // SH degree
    append<std::uint8_t>(payload, 12); // fractional bits (unused by version 1)
    append<std::uint8_t>(payload, 0);
    append<std::uint8_t>(payload, 0);
    for (float v : {1.5f, -2.0f, 0.25f, 0.5f, 3.0f, -0.125f}) append<std::uint16_t>(payload, floatToHalf(v));
    for (std::uint8_t a : {std::uint8_t(51), std::uint8_t(255)}) append<std::uint8_t>(payload, a);
    // Colour bytes are 255 · (0.15 · dc + 0.5) (SPZ's colour scale 0.15).
    for (std::uint8_t c : {std::uint8_t(128), std::uint8_t(0), std::uint8_t(255), std::uint8_t(64), std::uint8_t(192), std::uint8_t(32)})
        append<std::uint8_t>(payload, c);
    // Log-scales are byte / 16 - 10.
    for (std::uint8_t s : {std::uint8_t(112), std::uint8_t(96), std::uint8_t(80), std::uint8_t(160), std::uint8_t(144), std::uint8_t(128)})
        append<std::uint8_t>(payload, s);
    // Rotations: identity (127.5 rounds to 128), and 90° about z: z = 0.7071 → byte 218.
    for (std::uint8_t r : {std::uint8_t(128), std::uint8_t(128), std::uint8_t(128), std::uint8_t(128), std::uint8_t(128), std::uint8_t(218)})
        append<std::uint8_t>(payload, r);
    const std::string dir = test::tempDir("spz_v1");
    writeFileAtomically(dir + "/v1.spz", io::gzip(payload));
    const GaussianCloud g = loadSplats(dir + "/v1.spz");
    ASSERT_EQ(g.size(), 2u);
    EXPECT_EQ(g.convention, AxisConvention::RDF);
    const float means[6] = {1.5f, -2.0f, 0.25f, 0.5f, 3.0f, -0.125f};
    for (int k = 0; k < 6; ++k) EXPECT_FLOAT_EQ(g.means[k], means[k]);
    EXPECT_NEAR(g.alpha(0), 0.2f, 1e-5f);
    EXPECT_NEAR(g.log_scales[0], 112.0f / 16.0f - 10.0f, 1e-6f);
    EXPECT_NEAR(g.log_scales[5], 128.0f / 16.0f - 10.0f, 1e-6f);
    EXPECT_NEAR(g.sh_dc[0], (128.0f / 255.0f - 0.5f) / 0.15f, 1e-5f);
    EXPECT_NEAR(g.sh_dc[2], (255.0f / 255.0f - 0.5f) / 0.15f, 1e-5f);
    EXPECT_LT(orientationAngleDeg(g.rotation(0), Eigen::Quaternionf::Identity()), 1.0);
    const Eigen::Quaternionf about_z(Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitZ()));
    EXPECT_LT(orientationAngleDeg(g.rotation(1), about_z), 1.0) << g.rotation(1).coeffs().transpose();
}
