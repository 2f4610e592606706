// antimatter15 .splat and GaussianSplats3D .ksplat.
#include "sanitize.h"
#include "mrc/io/splat_formats.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/bytes.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mrc::io {

namespace {

constexpr std::size_t kSplatRecordBytes = 32;

float logOfPositive(float linear) { return std::log(std::max(linear, 1e-12f)); }
float logitOfByte(std::uint8_t byte) {
    const float a = std::clamp(byte / 255.0f, 0.25f / 255.0f, 1.0f - 0.25f / 255.0f);
    return std::log(a / (1.0f - a));
}
std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0l, 255l)); }

}  // namespace

GaussianCloud readSplat(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report) {
    if (bytes.size() % kSplatRecordBytes != 0)
        throw FileError(path, "size " + std::to_string(bytes.size()) + " is not a multiple of 32 bytes (truncated?)",
                        FileLocation::atByte(bytes.size() - bytes.size() % kSplatRecordBytes));
    const std::size_t n = bytes.size() / kSplatRecordBytes;
    GaussianCloud g;
    g.resize(n, 0);
    g.convention = AxisConvention::RDF;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t* r = bytes.data() + i * kSplatRecordBytes;
        float values[6];
        std::memcpy(values, r, sizeof values);
        for (int k = 0; k < 3; ++k) {
            g.means[3 * i + k] = values[k];
            g.log_scales[3 * i + k] = logOfPositive(values[3 + k]);
            g.sh_dc[3 * i + k] = (r[24 + k] / 255.0f - 0.5f) / kShC0;
        }
        g.opacity_logits[i] = logitOfByte(r[27]);
        for (int k = 0; k < 4; ++k) g.rotations[4 * i + k] = (r[28 + k] - 128.0f) / 128.0f;  // w x y z
    }
    sanitizeGaussians(g, path, report);
    return g;
}

void writeSplat(const std::string& path, const GaussianCloud& g) {
    g.validate();
    std::vector<std::uint8_t> out(g.size() * kSplatRecordBytes);
    for (std::size_t i = 0; i < g.size(); ++i) {
        std::uint8_t* r = out.data() + i * kSplatRecordBytes;
        float values[6];
        const Eigen::Vector3f sigma = g.sigma(i);
        for (int k = 0; k < 3; ++k) {
            values[k] = g.means[3 * i + k];
            values[3 + k] = sigma[k];
            r[24 + k] = toByte(g.dcColor(i)[k] * 255.0f);
        }
        std::memcpy(r, values, sizeof values);
        r[27] = toByte(g.alpha(i) * 255.0f);
        const Eigen::Quaternionf q = g.rotation(i).normalized();
        const float wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
        for (int k = 0; k < 4; ++k) r[28 + k] = toByte(wxyz[k] * 128.0f + 128.0f);
    }
    writeFileAtomically(path, out);
}

// --- .ksplat ------------------------------------------------------------------------------

namespace {

constexpr std::size_t kKsplatMainHeader = 4096;
constexpr std::size_t kKsplatSectionHeader = 1024;

struct KsplatLayout {
    std::size_t center, scale, rotation, color, harmonic;  // bytes per item
    std::uint32_t default_quantisation_range;
};
constexpr KsplatLayout kKsplatLayouts[3] = {
    {12, 12, 16, 4, 4, 1},
    {6, 6, 8, 4, 2, 32767},
    {6, 6, 8, 4, 1, 32767},
};

}  // namespace

bool looksLikeKsplat(std::span<const std::uint8_t> head, std::size_t file_size) {
    if (head.size() < 24 || file_size < kKsplatMainHeader + kKsplatSectionHeader) return false;
    std::uint16_t level;
    std::memcpy(&level, head.data() + 20, 2);
    return head[0] == 0 && head[1] >= 1 && level <= 2;
}

GaussianCloud readKsplat(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report) {
    ByteReader main(bytes, path);
    if (bytes.size() < kKsplatMainHeader) main.fail(bytes.size(), "shorter than the 4096-byte .ksplat header");
    const std::uint8_t major = main.read<std::uint8_t>("version");
    const std::uint8_t minor = main.read<std::uint8_t>("version");
    if (major != 0 || minor < 1)
        main.fail(0, "unsupported .ksplat version " + std::to_string(major) + "." + std::to_string(minor));
    main.seek(4);
    const std::uint32_t max_sections = main.read<std::uint32_t>("section count");
    main.seek(16);
    const std::uint32_t total_splats = main.read<std::uint32_t>("splat count");
    const std::uint16_t level = main.read<std::uint16_t>("compression level");
    if (level > 2) main.fail(20, "unknown compression level " + std::to_string(level));
    main.seek(36);
    float sh_min = main.read<float>("SH range");
    float sh_max = main.read<float>("SH range");
    if (!std::isfinite(sh_min) || sh_min == 0.0f) sh_min = -1.5f;  // GaussianSplats3D's defaults
    if (!std::isfinite(sh_max) || sh_max == 0.0f) sh_max = 1.5f;
    if (static_cast<std::uint64_t>(max_sections) * kKsplatSectionHeader > bytes.size() - kKsplatMainHeader)
        main.fail(4, std::to_string(max_sections) + " section headers do not fit in the file");
    const KsplatLayout& layout = kKsplatLayouts[level];

    // First pass over the section headers: SH degree and the real splat count.
    int degree = 0;
    std::uint64_t counted = 0;
    for (std::uint32_t s = 0; s < max_sections; ++s) {
        ByteReader section(bytes.subspan(kKsplatMainHeader + s * kKsplatSectionHeader, kKsplatSectionHeader), path,
                           kKsplatMainHeader + s * kKsplatSectionHeader);
        const std::uint32_t count = section.read<std::uint32_t>("section splat count");
        section.seek(40);
        const std::uint16_t section_degree = section.read<std::uint16_t>("SH degree");
        if (section_degree > 2) section.fail(40, "SH degree " + std::to_string(section_degree) + " (at most 2 in .ksplat)");
        if (count) degree = std::max<int>(degree, section_degree);
        counted += count;
    }
    if (counted != total_splats)
        report.warn(sentence("ReadWarning", "%1: header says %2 splats, sections hold %3").with(path, total_splats, counted));
    // Every splat needs at least its centre, scale, rotation and colour bytes.
    const std::size_t min_record = layout.center + layout.scale + layout.rotation + layout.color;
    if (counted * min_record > bytes.size()) main.fail(16, "sections claim more splats than the file can hold");

    GaussianCloud g;
    g.resize(counted, degree);
    g.convention = AxisConvention::RDF;
    const std::size_t model_k = static_cast<std::size_t>(g.shRestPerChannel());
    std::size_t out = 0;
    std::size_t data_offset = kKsplatMainHeader + static_cast<std::size_t>(max_sections) * kKsplatSectionHeader;
    for (std::uint32_t s = 0; s < max_sections; ++s) {
        const std::size_t header_at = kKsplatMainHeader + s * kKsplatSectionHeader;
        ByteReader section(bytes.subspan(header_at, kKsplatSectionHeader), path, header_at);
        const std::uint32_t count = section.read<std::uint32_t>("splat count");
        const std::uint32_t capacity = section.read<std::uint32_t>("splat capacity");
        const std::uint32_t bucket_size = section.read<std::uint32_t>("bucket size");
        const std::uint32_t bucket_count = section.read<std::uint32_t>("bucket count");
        const float block_size = section.read<float>("bucket block size");
        const std::uint16_t bucket_storage = section.read<std::uint16_t>("bucket storage size");
        section.seek(24);
        std::uint32_t range = section.read<std::uint32_t>("quantisation range");
        if (range == 0) range = layout.default_quantisation_range;
        section.seek(32);
        const std::uint32_t full_buckets = section.read<std::uint32_t>("full bucket count");
        const std::uint32_t partial_buckets = section.read<std::uint32_t>("partial bucket count");
        const std::uint16_t section_degree = section.read<std::uint16_t>("SH degree");
        if (count > capacity) section.fail(0, "section holds more splats than its capacity");
        const std::size_t harmonics = 3 * static_cast<std::size_t>(shRestCoefficientCount(section_degree));
        const std::size_t record = min_record + harmonics * layout.harmonic;
        const std::uint64_t bucket_bytes = static_cast<std::uint64_t>(bucket_storage) * bucket_count + 4ull * partial_buckets;
        const std::uint64_t section_bytes = bucket_bytes + static_cast<std::uint64_t>(record) * capacity;
        if (data_offset > bytes.size() || section_bytes > bytes.size() - data_offset)
            throw FileError(path, "section " + std::to_string(s) + " runs past the end of the file (truncated)",
                            FileLocation::atByte(data_offset));
        if (level > 0 && (static_cast<std::uint64_t>(bucket_count) * 12 + 4ull * partial_buckets > bucket_bytes ||
                          full_buckets + partial_buckets > bucket_count ||
                          static_cast<std::uint64_t>(full_buckets) * bucket_size > count + 0ull))
            throw FileError(path, "section " + std::to_string(s) + " has an inconsistent bucket table",
                            FileLocation::atByte(header_at + 12));
        const std::uint8_t* partial_sizes = bytes.data() + data_offset;
        const std::uint8_t* centres = partial_sizes + 4 * partial_buckets;
        const std::uint8_t* data = bytes.data() + data_offset + bucket_bytes;
        const float position_scale = block_size / 2.0f / static_cast<float>(range);

        std::uint32_t partial = full_buckets;
        std::uint64_t partial_base = static_cast<std::uint64_t>(full_buckets) * bucket_size;
        auto partialSize = [&](std::uint32_t index) {
            std::uint32_t size;
            std::memcpy(&size, partial_sizes + 4 * (index - full_buckets), 4);
            return size;
        };
        for (std::uint32_t i = 0; i < count; ++i, ++out) {
            const std::uint8_t* r = data + static_cast<std::size_t>(i) * record;
            auto f16 = [&](std::size_t offset) {
                std::uint16_t h;
                std::memcpy(&h, r + offset, 2);
                return halfToFloat(h);
            };
            auto f32 = [&](std::size_t offset) {
                float v;
                std::memcpy(&v, r + offset, 4);
                return v;
            };
            const std::size_t scale_at = layout.center, rotation_at = scale_at + layout.scale;
            const std::size_t color_at = rotation_at + layout.rotation, sh_at = color_at + layout.color;
            if (level == 0) {
                for (int k = 0; k < 3; ++k) g.means[3 * out + k] = f32(4 * k);
            } else {
                std::uint32_t bucket;
                if (i < static_cast<std::uint64_t>(full_buckets) * bucket_size) {
                    bucket = bucket_size ? i / bucket_size : 0;
                } else {
                    while (partial < full_buckets + partial_buckets && i >= partial_base + partialSize(partial)) {
                        partial_base += partialSize(partial);
                        ++partial;
                    }
                    bucket = std::min(partial, bucket_count ? bucket_count - 1 : 0);
                }
                for (int k = 0; k < 3; ++k) {
                    std::uint16_t q;
                    std::memcpy(&q, r + 2 * k, 2);
                    float centre;
                    std::memcpy(&centre, centres + (static_cast<std::size_t>(bucket) * 3 + k) * 4, 4);
                    g.means[3 * out + k] = (static_cast<float>(q) - static_cast<float>(range)) * position_scale + centre;
                }
            }
            for (int k = 0; k < 3; ++k) {
                const float linear = level == 0 ? f32(scale_at + 4 * k) : f16(scale_at + 2 * k);
                g.log_scales[3 * out + k] = logOfPositive(linear);
                g.sh_dc[3 * out + k] = (r[color_at + k] / 255.0f - 0.5f) / kShC0;
            }
            for (int k = 0; k < 4; ++k)
                g.rotations[4 * out + k] = level == 0 ? f32(rotation_at + 4 * k) : f16(rotation_at + 2 * k);
            g.opacity_logits[out] = logitOfByte(r[color_at + 3]);
            // SH: band 1 for R, G, B (3 each), then band 2 for R, G, B (5 each).
            const std::size_t section_k = harmonics / 3;
            for (std::size_t j = 0; j < harmonics; ++j) {
                std::size_t channel, coefficient;
                if (j < 9) {
                    channel = j / 3;
                    coefficient = j % 3;
                } else {
                    channel = (j - 9) / 5;
                    coefficient = 3 + (j - 9) % 5;
                }
                float value;
                if (level == 0) value = f32(sh_at + 4 * j);
                else if (level == 1) value = f16(sh_at + 2 * j);
                else value = sh_min + (r[sh_at + j] / 255.0f) * (sh_max - sh_min);
                if (coefficient < model_k && section_k > 0) g.sh_rest[(out * model_k + coefficient) * 3 + channel] = value;
            }
        }
        data_offset += section_bytes;
    }
    sanitizeGaussians(g, path, report);
    return g;
}

}  // namespace mrc::io
