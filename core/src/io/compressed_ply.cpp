// PlayCanvas / SuperSplat compressed PLY.
#include "sanitize.h"
#include "mrc/io/ply.h"
#include "mrc/io/splat_formats.h"
#include "mrc/util/error.h"

#include <cmath>

namespace mrc::io {

namespace {

constexpr std::size_t kChunkSplats = 256;

float unorm(std::uint32_t value, int bits) {
    const std::uint32_t max = (1u << bits) - 1;
    return static_cast<float>(value & max) / static_cast<float>(max);
}
float lerp(float a, float b, float t) { return a * (1.0f - t) + b * t; }
float logitClamped(float a) {
    a = std::clamp(a, 0.25f / 255.0f, 1.0f - 0.25f / 255.0f);
    return std::log(a / (1.0f - a));
}

}  // namespace

GaussianCloud readCompressedPly(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report) {
    ply::Reader reader(bytes, path);
    const ply::Header& header = reader.header();
    const int chunk_index = header.findElement("chunk");
    const int vertex_index = header.findElement("vertex");
    if (chunk_index < 0 || vertex_index < 0) throw FileError(path, "compressed PLY needs 'chunk' and 'vertex' elements");
    const ply::Element& chunk = header.elements[static_cast<std::size_t>(chunk_index)];
    const ply::Element& vertex = header.elements[static_cast<std::size_t>(vertex_index)];
    const std::size_t n = vertex.count;
    if ((n + kChunkSplats - 1) / kChunkSplats != chunk.count)
        throw FileError(path, std::to_string(chunk.count) + " chunks cannot hold " + std::to_string(n) +
                                  " splats (256 per chunk)");

    static const char* kChunkNames[] = {"min_x", "min_y", "min_z", "max_x", "max_y", "max_z",
                                        "min_scale_x", "min_scale_y", "min_scale_z", "max_scale_x", "max_scale_y",
                                        "max_scale_z", "min_r", "min_g", "min_b", "max_r", "max_g", "max_b"};
    const bool chunk_colours = chunk.findProperty("min_r") >= 0;
    const int chunk_fields = chunk_colours ? 18 : 12;
    std::vector<float> chunks(chunk.count * 18, 0.0f);
    std::vector<ply::Target> chunk_targets;
    for (int f = 0; f < chunk_fields; ++f) {
        const int p = chunk.findProperty(kChunkNames[f]);
        if (p < 0) throw FileError(path, std::string("chunk element has no '") + kChunkNames[f] + "'");
        chunk_targets.push_back({p, chunks.data() + f, ply::Type::Float32, 18});
    }
    reader.read(chunk_index, chunk_targets);

    std::vector<std::uint32_t> packed(4 * n);
    std::vector<ply::Target> vertex_targets;
    const char* kPacked[] = {"packed_position", "packed_rotation", "packed_scale", "packed_color"};
    for (int f = 0; f < 4; ++f) {
        const int p = vertex.findProperty(kPacked[f]);
        if (p < 0) throw FileError(path, std::string("vertex element has no '") + kPacked[f] + "'");
        if (vertex.properties[static_cast<std::size_t>(p)].type != ply::Type::UInt32)
            throw FileError(path, std::string("'") + kPacked[f] + "' must be uint");
        vertex_targets.push_back({p, packed.data() + f, ply::Type::UInt32, 4});
    }
    reader.read(vertex_index, vertex_targets);

    // Optional SH: uint8 f_rest_* in channel-major order, as in INRIA PLY.
    int degree = 0;
    const int sh_index = header.findElement("sh");
    std::vector<std::uint8_t> sh;
    std::size_t rest = 0;
    if (sh_index >= 0) {
        const ply::Element& sh_element = header.elements[static_cast<std::size_t>(sh_index)];
        rest = sh_element.properties.size();
        degree = rest % 3 == 0 ? shDegreeForRestCount(static_cast<int>(rest / 3)) : -1;
        if (degree <= 0) throw FileError(path, "sh element has " + std::to_string(rest) + " properties (expected 9, 24 or 45)");
        if (sh_element.count != n) throw FileError(path, "sh element count differs from the vertex count");
        sh.resize(n * rest);
        std::vector<ply::Target> sh_targets;
        for (std::size_t j = 0; j < rest; ++j) {
            const int p = sh_element.findProperty("f_rest_" + std::to_string(j));
            if (p < 0) throw FileError(path, "sh element has no f_rest_" + std::to_string(j));
            sh_targets.push_back({p, sh.data() + j, ply::Type::UInt8, rest});
        }
        reader.read(sh_index, sh_targets);
    }

    GaussianCloud g;
    g.resize(n, degree);
    g.convention = AxisConvention::RDF;
    g.comments = header.comments;
    for (std::size_t i = 0; i < n; ++i) {
        const float* c = &chunks[(i / kChunkSplats) * 18];
        const std::uint32_t position = packed[4 * i], rotation = packed[4 * i + 1], scale = packed[4 * i + 2],
                            colour = packed[4 * i + 3];
        const float p[3] = {unorm(position >> 21, 11), unorm(position >> 11, 10), unorm(position, 11)};
        const float s[3] = {unorm(scale >> 21, 11), unorm(scale >> 11, 10), unorm(scale, 11)};
        const float rgba[4] = {unorm(colour >> 24, 8), unorm(colour >> 16, 8), unorm(colour >> 8, 8), unorm(colour, 8)};
        for (int k = 0; k < 3; ++k) {
            g.means[3 * i + k] = lerp(c[k], c[3 + k], p[k]);
            g.log_scales[3 * i + k] = lerp(c[6 + k], c[9 + k], s[k]);
            const float linear = chunk_colours ? lerp(c[12 + k], c[15 + k], rgba[k]) : rgba[k];
            g.sh_dc[3 * i + k] = (linear - 0.5f) / kShC0;
        }
        g.opacity_logits[i] = logitClamped(rgba[3]);
        // Smallest three over (rot_0..rot_3) = (w, x, y, z): 2 bits name the largest, 10 bits each
        // for the others in order, scaled into ±sqrt(1/2).
        const float norm = 1.0f / (std::sqrt(2.0f) * 0.5f);
        const float a = (unorm(rotation >> 20, 10) - 0.5f) * norm, b = (unorm(rotation >> 10, 10) - 0.5f) * norm,
                    d = (unorm(rotation, 10) - 0.5f) * norm;
        const float m = std::sqrt(std::max(0.0f, 1.0f - (a * a + b * b + d * d)));
        float* q = &g.rotations[4 * i];
        switch (rotation >> 30) {
            case 0: q[0] = m, q[1] = a, q[2] = b, q[3] = d; break;
            case 1: q[0] = a, q[1] = m, q[2] = b, q[3] = d; break;
            case 2: q[0] = a, q[1] = b, q[2] = m, q[3] = d; break;
            default: q[0] = a, q[1] = b, q[2] = d, q[3] = m; break;
        }
        if (!sh.empty()) {
            const std::size_t k_count = rest / 3;
            for (std::size_t j = 0; j < rest; ++j) {
                const std::uint8_t v = sh[i * rest + j];
                const float t = v == 0 ? 0.0f : v == 255 ? 1.0f : (v + 0.5f) / 256.0f;
                g.sh_rest[(i * k_count + j % k_count) * 3 + j / k_count] = (t - 0.5f) * 8.0f;
            }
        }
    }
    sanitizeGaussians(g, path, report);
    return g;
}

}  // namespace mrc::io
