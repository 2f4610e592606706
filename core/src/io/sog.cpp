// PlayCanvas SOG (version 2).
#include "sanitize.h"
#include "mrc/io/load.h"
#include "mrc/io/splat_formats.h"
#include "mrc/util/error.h"
#include "mrc/util/mapped_file.h"

#include <nlohmann/json.hpp>
#include <webp/decode.h>
#include <zip.h>

#include <cmath>
#include <filesystem>
#include <memory>

namespace mrc::io {

namespace {

// Reads named files from a .sog zip or from the folder holding meta.json.
class SogFiles {
public:
    explicit SogFiles(const std::string& path) : path_(path) {
        if (extensionOf(path) == "json") {
            folder_ = std::filesystem::path(path).parent_path();
            meta_name_ = std::filesystem::path(path).filename().string();
            return;
        }
        int error = 0;
        archive_ = zip_open(path.c_str(), ZIP_RDONLY, &error);
        if (!archive_) {
            zip_error_t z;
            zip_error_init_with_code(&z, error);
            const std::string message = zip_error_strerror(&z);
            zip_error_fini(&z);
            throw FileError(path, "not a readable zip archive: " + message);
        }
        meta_name_ = "meta.json";
    }
    ~SogFiles() {
        if (archive_) zip_discard(archive_);
    }
    SogFiles(const SogFiles&) = delete;
    SogFiles& operator=(const SogFiles&) = delete;

    const std::string& metaName() const { return meta_name_; }

    std::vector<std::uint8_t> read(const std::string& name, std::size_t limit) const {
        if (name.find("..") != std::string::npos || name.find('/') == 0)
            throw FileError(path_, "meta.json names a file outside the bundle: '" + name + "'");
        if (!archive_) {
            const std::filesystem::path file = folder_ / name;
            const MappedFile mapped(file.string());
            if (mapped.size() > limit) throw FileError(file.string(), "larger than " + std::to_string(limit) + " bytes");
            return {mapped.data(), mapped.data() + mapped.size()};
        }
        zip_stat_t stat;
        zip_stat_init(&stat);
        if (zip_stat(archive_, name.c_str(), 0, &stat) != 0 || !(stat.valid & ZIP_STAT_SIZE))
            throw FileError(path_, "bundle has no entry '" + name + "'");
        if (stat.size > limit)
            throw FileError(path_, "entry '" + name + "' claims " + std::to_string(stat.size) + " bytes, more than the " +
                                       std::to_string(limit) + " allowed (decompression bomb?)");
        std::unique_ptr<zip_file_t, decltype(&zip_fclose)> file(zip_fopen(archive_, name.c_str(), 0), &zip_fclose);
        if (!file) throw FileError(path_, "cannot open entry '" + name + "': " + zip_strerror(archive_));
        // Read at most the declared size plus one byte: an entry that inflates past its header is corrupt.
        std::vector<std::uint8_t> data(static_cast<std::size_t>(stat.size) + 1);
        const zip_int64_t got = zip_fread(file.get(), data.data(), data.size());
        if (got < 0) throw FileError(path_, "corrupt entry '" + name + "': " + zip_file_strerror(file.get()));
        if (static_cast<zip_uint64_t>(got) != stat.size)
            throw FileError(path_, "entry '" + name + "' holds " + std::to_string(got) + " bytes, its header says " +
                                       std::to_string(stat.size));
        data.resize(static_cast<std::size_t>(got));
        return data;
    }

private:
    std::string path_;
    zip_t* archive_ = nullptr;
    std::filesystem::path folder_;
    std::string meta_name_;
};

struct Texture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};

Texture decodeWebp(const std::vector<std::uint8_t>& bytes, const std::string& name, std::size_t needed_pixels,
                   const std::string& path) {
    Texture t;
    if (!WebPGetInfo(bytes.data(), bytes.size(), &t.width, &t.height))
        throw FileError(path, "'" + name + "' is not a WebP image");
    const std::uint64_t pixels = static_cast<std::uint64_t>(t.width) * static_cast<std::uint64_t>(t.height);
    if (pixels < needed_pixels)
        throw FileError(path, "'" + name + "' has " + std::to_string(pixels) + " pixels, " + std::to_string(needed_pixels) +
                                  " needed");
    if (pixels * 4 > kSogMaxEntryBytes) throw FileError(path, "'" + name + "' is too large an image");
    t.rgba.resize(static_cast<std::size_t>(pixels) * 4);
    if (!WebPDecodeRGBAInto(bytes.data(), bytes.size(), t.rgba.data(), t.rgba.size(), t.width * 4))
        throw FileError(path, "'" + name + "' is a corrupt WebP image");
    return t;
}

std::vector<float> codebook(const nlohmann::json& section, const std::string& path, const char* what) {
    const auto& book = section.at("codebook");
    if (!book.is_array() || book.size() != 256) throw FileError(path, std::string(what) + " codebook must have 256 entries");
    std::vector<float> values;
    for (const auto& v : book) values.push_back(v.get<float>());
    return values;
}

std::string fileName(const nlohmann::json& section, std::size_t index, const std::string& path, const char* what) {
    const auto& files = section.at("files");
    if (!files.is_array() || files.size() <= index)
        throw FileError(path, std::string(what) + " lists too few files in meta.json");
    return files[index].get<std::string>();
}

float inverseLogTransform(float v) {
    const float e = std::exp(std::abs(v)) - 1.0f;
    return v < 0 ? -e : e;
}

}  // namespace

bool looksLikeSog(std::span<const std::uint8_t> head, const std::string& path) {
    const std::string extension = extensionOf(path);
    if (extension == "sog") return head.size() >= 4 && head[0] == 'P' && head[1] == 'K';
    if (std::filesystem::path(path).filename() == "meta.json") {
        const std::string text(head.begin(), head.end());
        return text.find("\"means\"") != std::string::npos && text.find("\"quats\"") != std::string::npos;
    }
    return false;
}

GaussianCloud readSog(const std::string& path, ReadReport& report) {
    const SogFiles files(path);
    nlohmann::json meta;
    try {
        const auto bytes = files.read(files.metaName(), kSogMaxMetaBytes);
        meta = nlohmann::json::parse(bytes.begin(), bytes.end());
    } catch (const nlohmann::json::exception& e) {
        throw FileError(path, std::string("meta.json is not valid JSON: ") + e.what());
    }
    try {
        const int version = meta.value("version", 1);
        if (version != 2)
            throw FileError(path, "SOG meta version " + std::to_string(version) + " is not supported (version 2 is)");
        const std::int64_t signed_count = meta.at("count").get<std::int64_t>();
        if (signed_count < 0 || signed_count > (std::int64_t(1) << 28))
            throw FileError(path, "meta.json count " + std::to_string(signed_count) + " is out of range");
        const std::size_t n = static_cast<std::size_t>(signed_count);
        // Real bundles take several bytes per splat even compressed; a count far beyond what the
        // file could hold (a constant texture inflates to any size) is refused before allocating.
        std::error_code ec;
        const std::uintmax_t bundle_bytes = std::filesystem::is_directory(std::filesystem::path(path).parent_path(), ec) &&
                                                    extensionOf(path) == "json"
                                                ? std::uintmax_t(1) << 40
                                                : std::filesystem::file_size(path, ec);
        if (!ec && n > bundle_bytes * 64)
            throw FileError(path, "meta.json count " + std::to_string(n) + " is more than a " +
                                      std::to_string(bundle_bytes) + "-byte bundle can hold");
        const auto& means = meta.at("means");
        const auto mins = means.at("mins").get<std::vector<float>>();
        const auto maxs = means.at("maxs").get<std::vector<float>>();
        if (mins.size() != 3 || maxs.size() != 3) throw FileError(path, "means mins/maxs need 3 values each");

        int degree = 0;
        std::size_t palette = 0;
        const nlohmann::json* sh = meta.contains("shN") ? &meta.at("shN") : nullptr;
        if (sh) {
            degree = sh->at("bands").get<int>();
            palette = sh->at("count").get<std::size_t>();
            if (degree < 0 || degree > 3) throw FileError(path, "shN bands must be 0..3");
        }
        GaussianCloud g;
        g.resize(n, degree);
        g.convention = AxisConvention::RDF;
        auto texture = [&](const nlohmann::json& section, std::size_t index, const char* what) {
            const std::string name = fileName(section, index, path, what);
            return decodeWebp(files.read(name, kSogMaxEntryBytes), name, n, path);
        };

        const Texture lo = texture(means, 0, "means"), hi = texture(means, 1, "means");
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) {
                const float q = static_cast<float>(lo.rgba[4 * i + k] | (hi.rgba[4 * i + k] << 8)) / 65535.0f;
                const float range = maxs[k] - mins[k];
                g.means[3 * i + k] = inverseLogTransform(mins[k] + (range != 0.0f ? range : 1.0f) * q);
            }
        const Texture quats = texture(meta.at("quats"), 0, "quats");
        std::size_t bad_tags = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint8_t* p = &quats.rgba[4 * i];
            float* q = &g.rotations[4 * i];  // w x y z
            if (p[3] < 252) {
                ++bad_tags;
                q[0] = 1, q[1] = q[2] = q[3] = 0;
                continue;
            }
            const int largest = p[3] - 252;
            float sum = 0.0f;
            for (int c = 0, j = 0; c < 4; ++c) {
                if (c == largest) continue;
                q[c] = (p[j++] / 255.0f * 2.0f - 1.0f) / std::sqrt(2.0f);
                sum += q[c] * q[c];
            }
            q[largest] = std::sqrt(std::max(0.0f, 1.0f - sum));
        }
        if (bad_tags) report.warn(sentence("ReadWarning", "%1: %2 quaternions had an invalid tag (identity used)").with(path, bad_tags));
        const auto& scales_meta = meta.at("scales");
        const std::vector<float> scale_book = codebook(scales_meta, path, "scales");
        const Texture scales = texture(scales_meta, 0, "scales");
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) g.log_scales[3 * i + k] = scale_book[scales.rgba[4 * i + k]];
        const auto& sh0_meta = meta.at("sh0");
        const std::vector<float> colour_book = codebook(sh0_meta, path, "sh0");
        const Texture sh0 = texture(sh0_meta, 0, "sh0");
        for (std::size_t i = 0; i < n; ++i) {
            for (int k = 0; k < 3; ++k) g.sh_dc[3 * i + k] = colour_book[sh0.rgba[4 * i + k]];
            const float a = std::clamp(sh0.rgba[4 * i + 3] / 255.0f, 0.25f / 255.0f, 1.0f - 0.25f / 255.0f);
            g.opacity_logits[i] = std::log(a / (1.0f - a));
        }
        if (sh && degree > 0) {
            const std::size_t k_count = static_cast<std::size_t>(g.shRestPerChannel());
            const std::vector<float> sh_book = codebook(*sh, path, "shN");
            const std::string centroid_name = fileName(*sh, 0, path, "shN");
            const Texture centroids = decodeWebp(files.read(centroid_name, kSogMaxEntryBytes), centroid_name, 0, path);
            const Texture labels = texture(*sh, 1, "shN");
            if (centroids.width != static_cast<int>(64 * k_count))
                throw FileError(path, "shN centroids are " + std::to_string(centroids.width) + " pixels wide, " +
                                          std::to_string(64 * k_count) + " expected");
            for (std::size_t i = 0; i < n; ++i) {
                const std::size_t label = labels.rgba[4 * i] | (labels.rgba[4 * i + 1] << 8);
                if (label >= palette) continue;
                const std::size_t row = label / 64;
                if (row >= static_cast<std::size_t>(centroids.height)) continue;
                for (std::size_t k = 0; k < k_count; ++k) {
                    const std::size_t x = (label % 64) * k_count + k;
                    const std::uint8_t* texel = &centroids.rgba[(row * static_cast<std::size_t>(centroids.width) + x) * 4];
                    for (int c = 0; c < 3; ++c) g.sh_rest[(i * k_count + k) * 3 + c] = sh_book[texel[c]];
                }
            }
        }
        sanitizeGaussians(g, path, report);
        return g;
    } catch (const nlohmann::json::exception& e) {
        throw FileError(path, std::string("meta.json is missing or mistypes a field: ") + e.what());
    }
}

}  // namespace mrc::io
