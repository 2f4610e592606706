// SOG bundles built by hand (a tiny zip with lossless WebP textures of chosen bytes), decoded and
// checked against values worked out from the format's definition.
#include "mrc/io/load.h"
#include "mrc/io/splat_formats.h"
#include "mrc/util/error.h"
#include "test_helpers.h"

#include <nlohmann/json.hpp>
#include <webp/encode.h>
#include <zip.h>

using namespace mrc;

namespace {

std::vector<std::uint8_t> webpOf(const std::vector<std::uint8_t>& rgba, int width, int height) {
    std::uint8_t* out = nullptr;
    const std::size_t size = WebPEncodeLosslessRGBA(rgba.data(), width, height, width * 4, &out);
    std::vector<std::uint8_t> bytes(out, out + size);
    WebPFree(out);
    return bytes;
}

void writeZip(const std::string& path, const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& entries) {
    std::filesystem::remove(path);
    int error = 0;
    zip_t* archive = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    ASSERT_NE(archive, nullptr);
    std::vector<std::vector<std::uint8_t>> keep;  // libzip reads the buffers at close
    for (const auto& [name, data] : entries) {
        keep.push_back(data);
        zip_source_t* source = zip_source_buffer(archive, keep.back().data(), keep.back().size(), 0);
        ASSERT_GE(zip_file_add(archive, name.c_str(), source, ZIP_FL_OVERWRITE), 0);
    }
    ASSERT_EQ(zip_close(archive), 0);
}

std::vector<float> ramp(float start, float step) {
    std::vector<float> book(256);
    for (int i = 0; i < 256; ++i) book[i] = start + step * i;
    return book;
}

// Two splats in a 2x1 texture set.
std::vector<std::pair<std::string, std::vector<std::uint8_t>>> bundle(nlohmann::json meta) {
    const std::vector<std::uint8_t> means_l = {0, 0, 0, 255, 255, 255, 255, 255};
    const std::vector<std::uint8_t> means_u = {0, 0, 0, 255, 255, 128, 0, 255};
    // Splat 0: tag 252 (w largest), x = y = z = 0 -> identity. Splat 1: tag 255 (z largest), w and
    // x from 255 -> +1/sqrt(2), y from 128 -> ~0: z = sqrt(1 - 1/2 - 1/2) = 0.
    const std::vector<std::uint8_t> quats = {128, 128, 128, 252, 255, 255, 128, 255};
    const std::vector<std::uint8_t> scales = {0, 1, 2, 255, 10, 20, 30, 255};
    const std::vector<std::uint8_t> sh0 = {100, 110, 120, 255, 0, 0, 0, 0};
    return {{"meta.json", [&] {
                 const std::string text = meta.dump();
                 return std::vector<std::uint8_t>(text.begin(), text.end());
             }()},
            {"means_l.webp", webpOf(means_l, 2, 1)},
            {"means_u.webp", webpOf(means_u, 2, 1)},
            {"quats.webp", webpOf(quats, 2, 1)},
            {"scales.webp", webpOf(scales, 2, 1)},
            {"sh0.webp", webpOf(sh0, 2, 1)}};
}

nlohmann::json meta(std::int64_t count = 2) {
    return {{"version", 2},
            {"count", count},
            {"means", {{"mins", {-1.0, -2.0, 0.0}}, {"maxs", {1.0, 2.0, 0.0}}, {"files", {"means_l.webp", "means_u.webp"}}}},
            {"scales", {{"codebook", ramp(-10.0f, 0.05f)}, {"files", {"scales.webp"}}}},
            {"quats", {{"files", {"quats.webp"}}}},
            {"sh0", {{"codebook", ramp(-2.0f, 0.01f)}, {"files", {"sh0.webp"}}}}};
}

}  // namespace

TEST(Sog, DecodesHandBuiltBundle) {
    const std::string path = test::tempDir("sog") + "/scene.sog";
    writeZip(path, bundle(meta()));
    const io::LoadResult loaded = io::load(path);
    EXPECT_EQ(loaded.format, "sog");
    const auto& g = std::get<GaussianCloud>(loaded.data);
    ASSERT_EQ(g.size(), 2u);
    // Means: lerp(min, max, q / 65535) of log-transformed values, then sign(v) (e^|v| - 1).
    EXPECT_NEAR(g.means[0], -(std::exp(1.0f) - 1.0f), 1e-5);  // q = 0 -> -1
    EXPECT_NEAR(g.means[3], std::exp(1.0f) - 1.0f, 1e-5);     // q = 65535 -> +1
    // Splat 1's y: low byte 255, high byte 128 -> q = 33023 / 65535.
    const float qy = static_cast<float>(255 | (128 << 8)) / 65535.0f;
    EXPECT_NEAR(g.means[4], std::exp(-2.0f + 4.0f * qy) - 1.0f, 1e-5);
    // A zero range (min = max = 0) is read as a range of 1, as PlayCanvas does: q = 255 / 65535.
    EXPECT_NEAR(g.means[5], std::exp(255.0f / 65535.0f) - 1.0f, 1e-6);
    EXPECT_NEAR(g.rotations[0], 1.0f, 1e-4);                     // 128 decodes to +0.0028: near identity
    EXPECT_NEAR(g.rotations[4], 1.0f / std::sqrt(2.0f), 1e-5);   // splat 1: w
    EXPECT_NEAR(g.rotations[5], 1.0f / std::sqrt(2.0f), 1e-5);   //          x
    EXPECT_NEAR(g.log_scales[1], -10.0f + 0.05f * 1, 1e-5);
    EXPECT_NEAR(g.log_scales[5], -10.0f + 0.05f * 30, 1e-5);
    EXPECT_NEAR(g.sh_dc[2], -2.0f + 0.01f * 120, 1e-5);
    EXPECT_GT(g.alpha(0), 0.99f);
    EXPECT_LT(g.alpha(1), 0.01f);
}

TEST(Sog, RefusesBadBundles) {
    const std::string dir = test::tempDir("sog_bad");
    auto expectError = [&](const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& entries,
                           const std::string& needle) {
        writeZip(dir + "/bad.sog", entries);
        try {
            io::load(dir + "/bad.sog");
            ADD_FAILURE() << "accepted, expected " << needle;
        } catch (const FileError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectError(bundle(meta(5)), "pixels");  // more splats than texels
    expectError(bundle(meta(std::int64_t(1) << 27)), "more than a");  // refused before allocating
    auto missing = bundle(meta());
    missing.pop_back();
    expectError(missing, "no entry 'sh0.webp'");
    auto huge_meta = bundle(meta());
    huge_meta[0].second.resize(io::kSogMaxMetaBytes + 10, ' ');  // compresses to almost nothing
    expectError(huge_meta, "decompression bomb");
    auto escape = meta();
    escape["scales"]["files"] = {"../../etc/passwd"};
    expectError(bundle(escape), "outside the bundle");
    test::writeText(dir + "/notzip.sog", "PK not really a zip");
    EXPECT_THROW(io::load(dir + "/notzip.sog", {"sog", {}}), FileError);
}
