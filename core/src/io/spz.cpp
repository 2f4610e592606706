#include "mrc/io/compression.h"
#include "mrc/io/splat_formats.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/bytes.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mrc::io {

namespace {

constexpr std::uint32_t kSpzMagic = 0x5053474e;  // "NGSP"
constexpr std::size_t kLegacyHeaderBytes = 16;
constexpr std::size_t kNgspHeaderBytes = 32;
constexpr std::uint8_t kFlagAntialiased = 0x1;
constexpr std::uint8_t kFlagExtensions = 0x2;
constexpr float kColorScale = 0.15f;
// A header's point count is believed only up to this many points per byte of file (a generous
// compression ratio), so a tiny file claiming billions of splats is refused before allocating.
constexpr std::uint64_t kMaxPointsPerFileByte = 1024 / 9 + 1;

struct SpzHeader {
    std::uint32_t version = 0;
    std::uint32_t num_points = 0;
    std::uint8_t sh_degree = 0;
    std::uint8_t fractional_bits = 0;
    std::uint8_t flags = 0;
};

// Per channel SH coefficients stored for a degree (SPZ allows degree 4).
int shPerChannel(int degree) { return (degree + 1) * (degree + 1) - 1; }

struct AttributeSizes {
    std::size_t positions, alphas, colors, scales, rotations, sh;
    std::size_t total() const { return positions + alphas + colors + scales + rotations + sh; }
};

AttributeSizes attributeSizes(const SpzHeader& h) {
    const std::size_t n = h.num_points;
    return {n * (h.version == 1 ? 6 : 9), n, n * 3, n * 3, n * (h.version >= 3 ? 4 : 3),
            n * 3 * static_cast<std::size_t>(shPerChannel(h.sh_degree))};
}

void checkHeader(const SpzHeader& h, std::size_t file_size, const std::string& path) {
    if (h.version < 1 || h.version > 4)
        throw FileError(path, "unsupported SPZ version " + std::to_string(h.version), FileLocation::atByte(4));
    if (h.sh_degree > 4)
        throw FileError(path, "SH degree " + std::to_string(h.sh_degree) + " is out of range 0..4", FileLocation::atByte(12));
    if (h.fractional_bits > 24)
        throw FileError(path, "fractional bits " + std::to_string(h.fractional_bits) + " out of range 0..24",
                        FileLocation::atByte(13));
    if (h.num_points > file_size * kMaxPointsPerFileByte)
        throw FileError(path, "header claims " + std::to_string(h.num_points) + " splats, more than a " +
                                  std::to_string(file_size) + "-byte file can hold",
                        FileLocation::atByte(8));
}

float alphaToLogit(std::uint8_t byte) {
    // Clamped so 0 and 255 stay finite and re-encode to the same byte.
    const float a = std::clamp(byte / 255.0f, 0.25f / 255.0f, 1.0f - 0.25f / 255.0f);
    return std::log(a / (1.0f - a));
}

GaussianCloud decode(const SpzHeader& h, std::span<const std::uint8_t> positions, std::span<const std::uint8_t> alphas,
                     std::span<const std::uint8_t> colors, std::span<const std::uint8_t> scales,
                     std::span<const std::uint8_t> rotations, std::span<const std::uint8_t> sh, const std::string& path,
                     ReadReport& report, const SpzReadOptions& options) {
    const std::size_t n = h.num_points;
    const int degree = std::min<int>(h.sh_degree, 3);
    if (h.sh_degree > 3) report.warn(sentence("ReadWarning", "%1: SH degree 4 is kept only up to degree 3").with(path));
    GaussianCloud g;
    g.resize(n, degree);
    const AxisConvention file_axes = options.file_axes != AxisConvention::Unknown ? options.file_axes
                                     : h.version >= 3                            ? AxisConvention::RUB
                                                                                 : AxisConvention::RDF;
    g.convention = file_axes;
    g.antialiased = (h.flags & kFlagAntialiased) != 0;

    if (h.version == 1) {
        for (std::size_t i = 0; i < 3 * n; ++i) {
            std::uint16_t half;
            std::memcpy(&half, &positions[2 * i], 2);
            g.means[i] = halfToFloat(half);
        }
    } else {
        const float scale = 1.0f / static_cast<float>(1u << h.fractional_bits);
        for (std::size_t i = 0; i < 3 * n; ++i) {
            const std::uint8_t* p = &positions[3 * i];
            std::int32_t fixed = p[0] | (p[1] << 8) | (p[2] << 16);
            if (fixed & 0x800000) fixed |= static_cast<std::int32_t>(0xff000000u);
            g.means[i] = static_cast<float>(fixed) * scale;
        }
    }
    for (std::size_t i = 0; i < n; ++i) g.opacity_logits[i] = alphaToLogit(alphas[i]);
    for (std::size_t i = 0; i < 3 * n; ++i) {
        g.sh_dc[i] = (colors[i] / 255.0f - 0.5f) / kColorScale;
        g.log_scales[i] = scales[i] / 16.0f - 10.0f;
    }
    for (std::size_t i = 0; i < n; ++i) {
        float xyzw[4];
        if (h.version >= 3) {
            // Smallest three: 2 bits name the largest component; three 10-bit fields (sign + 9-bit
            // magnitude scaled by sqrt(1/2)) hold the others, the last one in the lowest bits.
            std::uint32_t packed;
            std::memcpy(&packed, &rotations[4 * i], 4);
            const int largest = static_cast<int>(packed >> 30);
            constexpr std::uint32_t kMask = (1u << 9) - 1;
            float sum = 0.0f;
            for (int c = 3; c >= 0; --c) {
                if (c == largest) continue;
                const float magnitude = static_cast<float>(M_SQRT1_2) * static_cast<float>(packed & kMask) / kMask;
                xyzw[c] = (packed >> 9) & 1 ? -magnitude : magnitude;
                sum += xyzw[c] * xyzw[c];
                packed >>= 10;
            }
            xyzw[largest] = std::sqrt(std::max(0.0f, 1.0f - sum));
        } else {
            float sum = 0.0f;
            for (int c = 0; c < 3; ++c) {
                xyzw[c] = rotations[3 * i + c] / 127.5f - 1.0f;
                sum += xyzw[c] * xyzw[c];
            }
            xyzw[3] = std::sqrt(std::max(0.0f, 1.0f - sum));
        }
        const float norm = std::sqrt(xyzw[0] * xyzw[0] + xyzw[1] * xyzw[1] + xyzw[2] * xyzw[2] + xyzw[3] * xyzw[3]);
        g.rotations[4 * i] = xyzw[3] / norm;
        g.rotations[4 * i + 1] = xyzw[0] / norm;
        g.rotations[4 * i + 2] = xyzw[1] / norm;
        g.rotations[4 * i + 3] = xyzw[2] / norm;
    }
    // SH: coefficient-major, RGB innermost, as in the model; degree 4 files drop their last band.
    const std::size_t file_stride = 3 * static_cast<std::size_t>(shPerChannel(h.sh_degree));
    const std::size_t model_stride = 3 * static_cast<std::size_t>(g.shRestPerChannel());
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < model_stride; ++k)
            g.sh_rest[i * model_stride + k] = (sh[i * file_stride + k] - 128.0f) / 128.0f;
    if (g.convention == AxisConvention::RUB) flipRdfRub(g);
    return g;
}

// The fields both header layouts share, in the same places: magic to flags (15 bytes).
SpzHeader readHeaderStart(ByteReader& in) {
    if (in.read<std::uint32_t>("SPZ magic") != kSpzMagic) in.fail(0, "not an SPZ payload (bad magic)");
    SpzHeader h;
    h.version = in.read<std::uint32_t>("version");
    h.num_points = in.read<std::uint32_t>("point count");
    h.sh_degree = in.read<std::uint8_t>("SH degree");
    h.fractional_bits = in.read<std::uint8_t>("fractional bits");
    h.flags = in.read<std::uint8_t>("flags");
    return h;
}

SpzHeader readLegacyHeader(ByteReader& in) {
    const SpzHeader h = readHeaderStart(in);
    in.read<std::uint8_t>("reserved");
    if (h.version == 4) in.fail(4, "version 4 data inside a gzip stream");
    return h;
}

GaussianCloud readLegacy(std::span<const std::uint8_t> payload, std::size_t file_size, const std::string& path,
                         ReadReport& report, const SpzReadOptions& options, bool compressed) {
    ByteReader in(payload, path);
    const SpzHeader h = readLegacyHeader(in);
    checkHeader(h, compressed ? file_size : payload.size() * kMaxPointsPerFileByte, path);
    const AttributeSizes sizes = attributeSizes(h);
    const char* where = compressed ? " (offsets are in the decompressed stream)" : "";
    auto take = [&](std::size_t count, const char* what) {
        if (count > in.remaining())
            in.fail(in.position(), std::string("truncated: ") + what + " needs " + std::to_string(count) + " bytes, " +
                                       std::to_string(in.remaining()) + " remain" + where);
        return in.take(count, what);
    };
    const auto positions = take(sizes.positions, "positions");
    const auto alphas = take(sizes.alphas, "alphas");
    const auto colors = take(sizes.colors, "colours");
    const auto scales = take(sizes.scales, "scales");
    const auto rotations = take(sizes.rotations, "rotations");
    const auto sh = take(sizes.sh, "spherical harmonics");
    if (in.remaining() > 0)
        report.warn(((h.flags & kFlagExtensions) ? sentence("ReadWarning", "%1: %2 bytes after the splat data ignored (extension records)")
                                                 : sentence("ReadWarning", "%1: %2 bytes after the splat data ignored"))
                        .with(path, in.remaining()));
    return decode(h, positions, alphas, colors, scales, rotations, sh, path, report, options);
}

GaussianCloud readNgsp(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report,
                       const SpzReadOptions& options) {
    ByteReader in(bytes, path);
    const SpzHeader h = readHeaderStart(in);
    const std::uint8_t stream_count = in.read<std::uint8_t>("stream count");
    const std::uint32_t toc_offset = in.read<std::uint32_t>("TOC offset");
    in.take(12, "reserved header bytes");
    checkHeader(h, bytes.size(), path);
    if (toc_offset < kNgspHeaderBytes || toc_offset > bytes.size())
        throw FileError(path, "TOC offset " + std::to_string(toc_offset) + " lies outside the file", FileLocation::atByte(16));

    // Extension records between the header and the TOC: [u32 type][u32 length][payload].
    in.seek(kNgspHeaderBytes);
    while (in.position() < toc_offset) {
        const std::size_t at = in.position();
        if (toc_offset - at < 8) in.fail(at, "extension record header runs into the TOC");
        const std::uint32_t type = in.read<std::uint32_t>("extension type");
        const std::uint32_t length = in.read<std::uint32_t>("extension length");
        if (length > toc_offset - in.position()) in.fail(at, "extension record runs past the TOC");
        in.take(length, "extension payload");
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%08x", type);
        report.warn(sentence("ReadWarning", "%1: byte %2: SPZ extension %3 (%4 bytes) not interpreted").with(path, at, std::string(hex), length));
    }

    const AttributeSizes sizes = attributeSizes(h);
    const std::size_t expected[6] = {sizes.positions, sizes.alphas, sizes.colors, sizes.scales, sizes.rotations, sizes.sh};
    const char* names[6] = {"positions", "alphas", "colours", "scales", "rotations", "spherical harmonics"};
    const int needed = h.sh_degree > 0 ? 6 : 5;
    if (stream_count < needed)
        throw FileError(path, "has " + std::to_string(stream_count) + " streams, SH degree " +
                                  std::to_string(h.sh_degree) + " needs " + std::to_string(needed),
                        FileLocation::atByte(15));
    in.seek(toc_offset);
    std::vector<std::pair<std::uint64_t, std::uint64_t>> toc(stream_count);
    for (auto& [compressed, uncompressed] : toc) {
        compressed = in.read<std::uint64_t>("TOC entry");
        uncompressed = in.read<std::uint64_t>("TOC entry");
    }
    std::vector<std::vector<std::uint8_t>> streams(6);
    std::size_t offset = in.position();
    for (int s = 0; s < stream_count; ++s) {
        const auto [compressed, uncompressed] = toc[static_cast<std::size_t>(s)];
        if (compressed > bytes.size() - offset)
            throw FileError(path, std::string("stream ") + std::to_string(s) + " runs past the end of the file (truncated)",
                            FileLocation::atByte(offset));
        if (s < needed) {
            if (uncompressed != expected[s])
                throw FileError(path, std::string("TOC: ") + names[s] + " stream holds " + std::to_string(uncompressed) +
                                          " bytes, " + std::to_string(h.num_points) + " splats need " +
                                          std::to_string(expected[s]),
                                FileLocation::atByte(toc_offset + 16 * static_cast<std::size_t>(s)));
            streams[static_cast<std::size_t>(s)] =
                zstdDecompress(bytes.subspan(offset, compressed), expected[s], path, offset);
        } else {
            report.warn(sentence("ReadWarning", "%1: byte %2: extra stream %3 ignored").with(path, offset, s));
        }
        offset += compressed;
    }
    if (offset < bytes.size()) report.warn(sentence("ReadWarning", "%1: %2 trailing bytes ignored").with(path, bytes.size() - offset));
    return decode(h, streams[0], streams[1], streams[2], streams[3], streams[4], streams[5], path, report, options);
}

// --- writing -------------------------------------------------------------------------------

std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0l, 255l)); }

struct EncodedAttributes {
    std::vector<std::uint8_t> positions, alphas, colors, scales, rotations, sh;
};

EncodedAttributes encode(const GaussianCloud& g, int fractional_bits) {
    const std::size_t n = g.size();
    EncodedAttributes e;
    e.positions.resize(9 * n);
    const double scale = std::ldexp(1.0, fractional_bits);
    for (std::size_t i = 0; i < 3 * n; ++i) {
        const long fixed = std::clamp(std::lround(g.means[i] * scale), -(1l << 23), (1l << 23) - 1);
        const auto u = static_cast<std::uint32_t>(fixed);
        e.positions[3 * i] = u & 0xff;
        e.positions[3 * i + 1] = (u >> 8) & 0xff;
        e.positions[3 * i + 2] = (u >> 16) & 0xff;
    }
    e.alphas.resize(n);
    for (std::size_t i = 0; i < n; ++i) e.alphas[i] = toByte(g.alpha(i) * 255.0f);
    e.colors.resize(3 * n);
    e.scales.resize(3 * n);
    for (std::size_t i = 0; i < 3 * n; ++i) {
        e.colors[i] = toByte((g.sh_dc[i] * kColorScale + 0.5f) * 255.0f);
        const float log_scale = std::isfinite(g.log_scales[i]) ? g.log_scales[i] : -10.0f;
        e.scales[i] = toByte((log_scale + 10.0f) * 16.0f);
    }
    e.rotations.resize(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Quaternionf q = g.rotation(i).normalized();
        float xyzw[4] = {q.x(), q.y(), q.z(), q.w()};
        int largest = 0;
        for (int c = 1; c < 4; ++c)
            if (std::abs(xyzw[c]) > std::abs(xyzw[largest])) largest = c;
        const float sign = xyzw[largest] < 0 ? -1.0f : 1.0f;
        constexpr std::uint32_t kMask = (1u << 9) - 1;
        std::uint32_t packed = static_cast<std::uint32_t>(largest);
        for (int c = 0; c < 4; ++c) {
            if (c == largest) continue;
            const float v = sign * xyzw[c];
            const auto magnitude = static_cast<std::uint32_t>(
                std::min<long>(kMask, std::lround(std::abs(v) / static_cast<float>(M_SQRT1_2) * kMask)));
            packed = (packed << 10) | (v < 0 ? (1u << 9) : 0u) | magnitude;
        }
        std::memcpy(&e.rotations[4 * i], &packed, 4);
    }
    e.sh.resize(g.sh_rest.size());
    for (std::size_t i = 0; i < g.sh_rest.size(); ++i) e.sh[i] = toByte(g.sh_rest[i] * 128.0f + 128.0f);
    return e;
}

int fittingFractionalBits(const GaussianCloud& g, int wanted) {
    float extent = 0.0f;
    for (float v : g.means) extent = std::max(extent, std::abs(v));
    int bits = std::clamp(wanted, 0, 24);
    while (bits > 0 && extent * std::ldexp(1.0f, bits) >= static_cast<float>((1 << 23) - 1)) --bits;
    return bits;
}

template <typename T>
void append(std::vector<std::uint8_t>& out, T value) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    out.insert(out.end(), p, p + sizeof(T));
}

}  // namespace

bool looksLikeSpz(std::span<const std::uint8_t> head) {
    if (isGzip(head)) return true;  // the caller confirms by extension or by decoding
    std::uint32_t magic = 0;
    if (head.size() >= 4) std::memcpy(&magic, head.data(), 4);
    return magic == kSpzMagic;
}

GaussianCloud readSpz(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report,
                      const SpzReadOptions& options) {
    std::uint32_t magic = 0, version = 0;
    if (bytes.size() >= 8) {
        std::memcpy(&magic, bytes.data(), 4);
        std::memcpy(&version, bytes.data() + 4, 4);
    }
    if (magic == kSpzMagic && version >= 4) return readNgsp(bytes, path, report, options);
    if (magic == kSpzMagic) return readLegacy(bytes, bytes.size(), path, report, options, false);
    if (!isGzip(bytes)) throw FileError(path, "not an SPZ file (neither NGSP nor gzip)", FileLocation::atByte(0));
    // Read the header first, then allow exactly what it declares (plus room for extension records).
    const std::vector<std::uint8_t> head = gunzip(bytes, kLegacyHeaderBytes, path, true);
    ByteReader header_reader(head, path);
    const SpzHeader h = readLegacyHeader(header_reader);
    checkHeader(h, bytes.size(), path);
    const std::size_t limit = kLegacyHeaderBytes + attributeSizes(h).total() + (1u << 20);
    const std::vector<std::uint8_t> payload = gunzip(bytes, limit, path);
    return readLegacy(payload, bytes.size(), path, report, options, true);
}

void writeSpz(const std::string& path, const GaussianCloud& cloud, const SpzWriteOptions& options) {
    cloud.validate();
    if (options.version != 3 && options.version != 4) throw ParameterError("SPZ writer: version must be 3 or 4");
    if (cloud.size() > 0xffffffffu) throw ParameterError("SPZ holds at most 2^32 - 1 splats");
    // The file is written in the specification's RUB axes.
    GaussianCloud rub = cloud;
    if (rub.convention != AxisConvention::RUB) {
        rub.convention = AxisConvention::RDF;
        flipRdfRub(rub);
    }
    const int bits = fittingFractionalBits(rub, options.fractional_bits);
    const EncodedAttributes e = encode(rub, bits);
    const std::uint8_t flags = cloud.antialiased ? kFlagAntialiased : 0;
    std::vector<std::uint8_t> file;
    if (options.version == 3) {
        std::vector<std::uint8_t> payload;
        append<std::uint32_t>(payload, kSpzMagic);
        append<std::uint32_t>(payload, 3);
        append<std::uint32_t>(payload, static_cast<std::uint32_t>(cloud.size()));
        append<std::uint8_t>(payload, static_cast<std::uint8_t>(cloud.sh_degree));
        append<std::uint8_t>(payload, static_cast<std::uint8_t>(bits));
        append<std::uint8_t>(payload, flags);
        append<std::uint8_t>(payload, 0);
        for (const auto* part : {&e.positions, &e.alphas, &e.colors, &e.scales, &e.rotations, &e.sh})
            payload.insert(payload.end(), part->begin(), part->end());
        file = gzip(payload);
    } else {
        std::vector<const std::vector<std::uint8_t>*> parts = {&e.positions, &e.alphas, &e.colors, &e.scales, &e.rotations};
        if (cloud.sh_degree > 0) parts.push_back(&e.sh);
        std::vector<std::vector<std::uint8_t>> compressed;
        for (const auto* part : parts) compressed.push_back(zstdCompress(*part));
        append<std::uint32_t>(file, kSpzMagic);
        append<std::uint32_t>(file, 4);
        append<std::uint32_t>(file, static_cast<std::uint32_t>(cloud.size()));
        append<std::uint8_t>(file, static_cast<std::uint8_t>(cloud.sh_degree));
        append<std::uint8_t>(file, static_cast<std::uint8_t>(bits));
        append<std::uint8_t>(file, flags);
        append<std::uint8_t>(file, static_cast<std::uint8_t>(parts.size()));
        append<std::uint32_t>(file, static_cast<std::uint32_t>(kNgspHeaderBytes));
        file.resize(kNgspHeaderBytes, 0);
        for (std::size_t s = 0; s < parts.size(); ++s) {
            append<std::uint64_t>(file, compressed[s].size());
            append<std::uint64_t>(file, parts[s]->size());
        }
        for (const auto& stream : compressed) file.insert(file.end(), stream.begin(), stream.end());
    }
    writeFileAtomically(path, file);
}

}  // namespace mrc::io
