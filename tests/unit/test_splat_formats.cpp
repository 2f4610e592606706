#include "mrc/io/load.h"
#include "mrc/io/splat_formats.h"
#include "mrc/util/error.h"
#include "mrc/util/atomic_file.h"
#include "mrc/io/compression.h"
#include "mrc/util/mapped_file.h"
#include "test_helpers.h"

using namespace mrc;

namespace {

GaussianCloud loadSplats(const std::string& path, const io::LoadOptions& options = {}) {
    io::LoadResult result = io::load(path, options);
    EXPECT_TRUE(std::holds_alternative<GaussianCloud>(result.data)) << path;
    return std::get<GaussianCloud>(std::move(result.data));
}

// Two decodings of the same splats agree within the coarser format's quantisation.
void expectSameSplats(const GaussianCloud& a, const GaussianCloud& b, const std::string& what, float position_tol = 2e-3f,
                      float log_scale_tol = 0.07f, float colour_tol = 0.02f, float alpha_tol = 0.01f,
                      float rotation_tol = 0.02f) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_LT((a.mean(i) - b.mean(i)).norm(), position_tol) << what << " splat " << i;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.log_scales[3 * i + k], b.log_scales[3 * i + k], log_scale_tol) << what;
        EXPECT_LT((a.dcColor(i) - b.dcColor(i)).cwiseAbs().maxCoeff(), colour_tol) << what << " splat " << i;
        EXPECT_NEAR(a.alpha(i), b.alpha(i), alpha_tol) << what << " splat " << i;
        // Orientation compared through the covariance, which is what renders: the quaternion of an
        // isotropic splat is arbitrary.
        const Eigen::Matrix3f ca = a.covariance(i), cb = b.covariance(i);
        EXPECT_LT((ca - cb).norm(), rotation_tol * ca.norm() + 0.15f * ca.norm() * log_scale_tol / 0.07f)
            << what << " splat " << i;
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
    for (std::size_t i = 0; i < g.size(); i += 997) EXPECT_NEAR(g.rotation(i).norm(), 1.0f, 1e-4f);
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
        expectSameSplats(original, back, name, 1e-3f, 0.07f, 0.01f, 0.004f, 0.01f);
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
