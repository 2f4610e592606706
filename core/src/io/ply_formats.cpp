#include "mrc/io/ply_formats.h"

#include "mrc/util/mapped_file.h"

#include "sanitize.h"

#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <set>

namespace mrc::io {

namespace {

using ply::Target;
using ply::Type;

bool isFloatType(Type type) { return type == Type::Float32 || type == Type::Float64; }

int vertexElement(const ply::Header& header, const std::string& path) {
    const int index = header.findElement("vertex");
    if (index < 0) throw FileError(path, "PLY file has no 'vertex' element");
    return index;
}

std::array<int, 3> findTriple(const ply::Element& element, const char* a, const char* b, const char* c) {
    return {element.findProperty(a), element.findProperty(b), element.findProperty(c)};
}
bool allFound(const std::array<int, 3>& p) { return p[0] >= 0 && p[1] >= 0 && p[2] >= 0; }

void addFloatTargets(std::vector<Target>& targets, const std::array<int, 3>& properties, float* destination,
                     std::size_t stride) {
    for (int k = 0; k < 3; ++k) targets.push_back({properties[k], destination + k, Type::Float32, stride});
}

}  // namespace

PlyContent classifyPly(const ply::Header& header) {
    const int vertex = header.findElement("vertex");
    if (vertex >= 0 && header.findElement("chunk") >= 0 &&
        header.elements[static_cast<std::size_t>(vertex)].findProperty("packed_position") >= 0)
        return PlyContent::CompressedGaussians;
    if (vertex >= 0) {
        const ply::Element& element = header.elements[static_cast<std::size_t>(vertex)];
        const bool gaussian_colour = element.findProperty("f_dc_0") >= 0;
        const bool gaussian_shape = element.findProperty("scale_0") >= 0 && element.findProperty("rot_0") >= 0 &&
                                    element.findProperty("opacity") >= 0;
        if (gaussian_shape || (gaussian_colour && element.findProperty("opacity") >= 0)) return PlyContent::Gaussians;
    }
    const int face = header.findElement("face");
    if (face >= 0 && header.elements[static_cast<std::size_t>(face)].count > 0) return PlyContent::Mesh;
    return PlyContent::PointCloud;
}

namespace {

// The readers proper, over a Reader of either kind (bytes in memory, or a mapped file).
PointCloud pointCloudFrom(const ply::Reader& reader, ReadReport& report) {
    const std::string& path = reader.path();
    const int vertex = vertexElement(reader.header(), path);
    const ply::Element& element = reader.header().elements[static_cast<std::size_t>(vertex)];
    const auto xyz = findTriple(element, "x", "y", "z");
    if (!allFound(xyz)) throw FileError(path, "the vertex element has no x, y, z properties");
    const std::size_t n = element.count;

    PointCloud cloud;
    std::set<int> used(xyz.begin(), xyz.end());
    std::vector<Target> targets;
    cloud.positions.resize(3 * n);
    addFloatTargets(targets, xyz, cloud.positions.data(), 3);

    const auto normals = findTriple(element, "nx", "ny", "nz");
    if (allFound(normals)) {
        cloud.normals.resize(3 * n);
        addFloatTargets(targets, normals, cloud.normals.data(), 3);
        used.insert(normals.begin(), normals.end());
    }
    std::array<int, 3> colour = findTriple(element, "red", "green", "blue");
    if (!allFound(colour)) colour = findTriple(element, "r", "g", "b");
    if (!allFound(colour)) colour = findTriple(element, "diffuse_red", "diffuse_green", "diffuse_blue");
    std::vector<float> float_colour;  // float colours are 0..1 by convention; scaled after reading
    const bool colour_is_float = allFound(colour) && isFloatType(element.properties[static_cast<std::size_t>(colour[0])].type);
    if (allFound(colour)) {
        cloud.colors.resize(3 * n);
        if (colour_is_float) {
            float_colour.resize(3 * n);
            addFloatTargets(targets, colour, float_colour.data(), 3);
        } else {
            for (int k = 0; k < 3; ++k) targets.push_back({colour[k], cloud.colors.data() + k, Type::UInt8, 3});
        }
        used.insert(colour.begin(), colour.end());
    }
    // Every other scalar property is kept by name. Reserve first: targets point into the vector.
    cloud.scalar_fields.reserve(element.properties.size());
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const ply::Property& property = element.properties[p];
        if (used.count(static_cast<int>(p)) || property.is_list) continue;
        cloud.scalar_fields.push_back({property.name, FloatArray(n)});
        targets.push_back({static_cast<int>(p), cloud.scalar_fields.back().values.data(), Type::Float32, 1});
    }
    reader.read(vertex, targets);

    if (colour_is_float)
        for (std::size_t i = 0; i < 3 * n; ++i) {
            const float v = float_colour[i] * 255.0f + 0.5f;
            cloud.colors[i] = !(v > 0.0f) ? 0 : v >= 255.0f ? 255 : static_cast<std::uint8_t>(v);
        }

    dropNonFinitePoints(cloud, path, "vertex", report);
    return cloud;
}

GaussianCloud gaussiansFrom(const ply::Reader& reader, ReadReport& report) {
    const std::string& path = reader.path();
    const int vertex = vertexElement(reader.header(), path);
    const ply::Element& element = reader.header().elements[static_cast<std::size_t>(vertex)];
    const std::size_t n = element.count;
    auto require = [&](const char* name) {
        const int p = element.findProperty(name);
        if (p < 0) throw FileError(path, std::string("Gaussian PLY has no '") + name + "' property");
        return p;
    };
    std::set<std::string> known = {"nx", "ny", "nz"};
    auto use = [&](const char* name) {
        known.insert(name);
        return require(name);
    };

    // SH degree from the f_rest_* count; they must be f_rest_0 .. f_rest_{M-1}.
    int rest_count = 0;
    for (const auto& p : element.properties)
        if (p.name.rfind("f_rest_", 0) == 0) ++rest_count;
    for (int j = 0; j < rest_count; ++j)
        if (element.findProperty("f_rest_" + std::to_string(j)) < 0)
            throw FileError(path, std::to_string(rest_count) + " f_rest properties but no f_rest_" + std::to_string(j) +
                                      ": they must be numbered 0.." + std::to_string(rest_count - 1));
    if (rest_count % 3 != 0 || shDegreeForRestCount(rest_count / 3) < 0)
        throw FileError(path, std::to_string(rest_count) + " f_rest properties: expected 0, 9, 24 or 45 (SH degree 0..3)");
    const int degree = shDegreeForRestCount(rest_count / 3);
    const std::size_t rest_per_channel = static_cast<std::size_t>(rest_count / 3);

    GaussianCloud cloud;
    {
        const SkipZeroFillScope every_value_is_read;  // each array is written in full below
        cloud.resize(n, degree);
    }
    cloud.convention = AxisConvention::RDF;
    cloud.comments = reader.header().comments;
    for (const auto& comment : cloud.comments)
        if (comment.find("antialiased") != std::string::npos && comment.find("antialiased=0") == std::string::npos &&
            comment.find("antialiased false") == std::string::npos)
            cloud.antialiased = true;

    std::vector<Target> targets;
    const int mean_props[3] = {use("x"), use("y"), use("z")};
    for (int k = 0; k < 3; ++k) targets.push_back({mean_props[k], cloud.means.data() + k, Type::Float32, 3});

    std::vector<std::uint8_t> rgb;  // Nerfstudio's uchar colour variant
    if (element.findProperty("f_dc_0") >= 0) {
        const int dc[3] = {use("f_dc_0"), use("f_dc_1"), use("f_dc_2")};
        for (int k = 0; k < 3; ++k) targets.push_back({dc[k], cloud.sh_dc.data() + k, Type::Float32, 3});
    } else if (element.findProperty("red") >= 0) {
        const int colour[3] = {use("red"), use("green"), use("blue")};
        rgb.resize(3 * n);
        for (int k = 0; k < 3; ++k) targets.push_back({colour[k], rgb.data() + k, Type::UInt8, 3});
    } else {
        throw FileError(path, "Gaussian PLY has neither f_dc_0..2 nor red, green, blue");
    }
    // File: f_rest[c * K + k] (channel-major). Model: sh_rest[(i * K + k) * 3 + c]. Read as one
    // transposed block where the f_rest properties are consecutive floats, else one by one.
    std::vector<ply::TransposedBlock> blocks;
    for (int j = 0; j < rest_count; ++j) known.insert("f_rest_" + std::to_string(j));
    if (rest_count > 0) {
        const ply::TransposedBlock block{element.findProperty("f_rest_0"), 3, static_cast<int>(rest_per_channel),
                                         cloud.sh_rest.data(), 3 * rest_per_channel};
        bool consecutive = true;
        for (int j = 0; j < rest_count; ++j) consecutive = consecutive && element.findProperty("f_rest_" + std::to_string(j)) == block.first_property + j;
        if (consecutive && reader.canReadBlock(vertex, block)) {
            blocks.push_back(block);
        } else {
            for (int j = 0; j < rest_count; ++j) {
                const std::size_t c = static_cast<std::size_t>(j) / rest_per_channel, k = static_cast<std::size_t>(j) % rest_per_channel;
                targets.push_back({element.findProperty("f_rest_" + std::to_string(j)), cloud.sh_rest.data() + k * 3 + c,
                                   Type::Float32, 3 * rest_per_channel});
            }
        }
    }
    targets.push_back({use("opacity"), cloud.opacity_logits.data(), Type::Float32, 1});
    cloud.surfels = element.findProperty("scale_2") < 0;
    const int scale_count = cloud.surfels ? 2 : 3;
    for (int k = 0; k < scale_count; ++k) {
        const std::string name = "scale_" + std::to_string(k);
        targets.push_back({use(name.c_str()), cloud.log_scales.data() + k, Type::Float32, 3});
    }
    for (int k = 0; k < 4; ++k) {
        const std::string name = "rot_" + std::to_string(k);
        targets.push_back({use(name.c_str()), cloud.rotations.data() + k, Type::Float32, 4});
    }
    std::string unknown;
    for (const auto& p : element.properties)
        if (!known.count(p.name)) unknown += (unknown.empty() ? "" : ", ") + p.name;
    if (!unknown.empty()) report.warn(sentence("ReadWarning", "%1: ignored vertex properties: %2").with(path, unknown));

    // Colours, surfels' third scale and the sanity checks per slice of records, while it is in cache.
    GaussianSanitizer sanitizer(cloud);
    // The SH block's finiteness comes from the reader only when that block is the whole of sh_rest.
    const bool rest_is_one_block = !blocks.empty();
    reader.read(vertex, targets, blocks, [&](std::uint64_t first, std::uint64_t last, bool blocks_finite) {
        if (!rgb.empty())
            for (std::size_t i = 3 * first; i < 3 * last; ++i) cloud.sh_dc[i] = (rgb[i] / 255.0f - 0.5f) / kShC0;
        if (cloud.surfels)
            for (std::size_t i = first; i < last; ++i) cloud.log_scales[3 * i + 2] = -std::numeric_limits<float>::infinity();
        sanitizer.check(first, last, rest_is_one_block && blocks_finite);
    });
    sanitizer.finish(path, report);
    return cloud;
}

}  // namespace

PointCloud readPlyPointCloud(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report) {
    return pointCloudFrom(ply::Reader(bytes, path), report);
}
PointCloud readPlyPointCloud(const MappedFile& file, ReadReport& report) { return pointCloudFrom(ply::Reader(file), report); }
GaussianCloud readPlyGaussians(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report) {
    return gaussiansFrom(ply::Reader(bytes, path), report);
}
GaussianCloud readPlyGaussians(const MappedFile& file, ReadReport& report) { return gaussiansFrom(ply::Reader(file), report); }

namespace {

// Appends a value's little-endian bytes.
template <typename T>
void put(std::string& buffer, T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    buffer.append(raw, sizeof(T));
}

void writePlyFile(const std::string& path, const ply::Header& header, std::size_t count,
                  const std::function<void(std::string&, std::size_t)>& write_record) {
    writeFileAtomically(path, [&](std::ostream& out) {
        const std::string text = ply::writeHeader(header);
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        std::string buffer;
        constexpr std::size_t kChunk = 8192;
        for (std::size_t start = 0; start < count; start += kChunk) {
            buffer.clear();
            for (std::size_t i = start; i < std::min(count, start + kChunk); ++i) write_record(buffer, i);
            out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        }
    });
}

}  // namespace

void writePlyPointCloud(const std::string& path, const PointCloud& cloud, PlyEncodingChoice encoding) {
    cloud.validate();
    ply::Header header;
    header.encoding = encoding == PlyEncodingChoice::Ascii ? ply::Encoding::Ascii : ply::Encoding::BinaryLittleEndian;
    ply::Element vertex{"vertex", cloud.size(), {}};
    for (const char* name : {"x", "y", "z"}) vertex.properties.push_back({name, Type::Float32});
    if (cloud.hasNormals())
        for (const char* name : {"nx", "ny", "nz"}) vertex.properties.push_back({name, Type::Float32});
    if (cloud.hasColors())
        for (const char* name : {"red", "green", "blue"}) vertex.properties.push_back({name, Type::UInt8});
    for (const auto& field : cloud.scalar_fields) vertex.properties.push_back({field.name, Type::Float32});
    header.elements.push_back(vertex);
    const bool ascii = encoding == PlyEncodingChoice::Ascii;
    writePlyFile(path, header, cloud.size(), [&](std::string& out, std::size_t i) {
        auto value = [&](float v) {
            if (ascii) {
                char text[32];
                const int length = std::snprintf(text, sizeof text, "%.9g ", static_cast<double>(v));
                out.append(text, static_cast<std::size_t>(length));
            } else {
                put(out, v);
            }
        };
        for (int k = 0; k < 3; ++k) value(cloud.positions[3 * i + k]);
        if (cloud.hasNormals())
            for (int k = 0; k < 3; ++k) value(cloud.normals[3 * i + k]);
        if (cloud.hasColors())
            for (int k = 0; k < 3; ++k) {
                if (ascii) out += std::to_string(cloud.colors[3 * i + k]) + " ";
                else put(out, cloud.colors[3 * i + k]);
            }
        for (const auto& field : cloud.scalar_fields) value(field.values[i]);
        if (ascii) out.back() = '\n';
    });
}

void writePlyGaussians(const std::string& path, const GaussianCloud& cloud) {
    cloud.validate();
    ply::Header header;
    header.comments = cloud.comments;
    if (cloud.convention == AxisConvention::RUB) {
        // Splats in the world frame (y up, as loadIntoWorld leaves them): say so, as Brush does,
        // or a reader would take the PLY for COLMAP's y-down axes. An older statement no longer holds.
        std::erase_if(header.comments, [](const std::string& c) {
            std::string lower;
            for (char ch : c) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            return lower.find("vertical axis") != std::string::npos;
        });
        header.comments.push_back("Vertical axis: y");
    }
    ply::Element vertex{"vertex", cloud.size(), {}};
    const int rest_per_channel = cloud.shRestPerChannel();
    std::vector<std::string> names = {"x", "y", "z", "nx", "ny", "nz", "f_dc_0", "f_dc_1", "f_dc_2"};
    for (int j = 0; j < 3 * rest_per_channel; ++j) names.push_back("f_rest_" + std::to_string(j));
    names.push_back("opacity");
    names.insert(names.end(), {"scale_0", "scale_1"});
    if (!cloud.surfels) names.push_back("scale_2");
    names.insert(names.end(), {"rot_0", "rot_1", "rot_2", "rot_3"});
    for (const auto& name : names) vertex.properties.push_back({name, Type::Float32});
    header.elements.push_back(vertex);
    const std::size_t k_count = static_cast<std::size_t>(rest_per_channel);
    writePlyFile(path, header, cloud.size(), [&](std::string& out, std::size_t i) {
        for (int k = 0; k < 3; ++k) put(out, cloud.means[3 * i + k]);
        for (int k = 0; k < 3; ++k) put(out, 0.0f);  // normals: unused by 3DGS, written as INRIA does
        for (int k = 0; k < 3; ++k) put(out, cloud.sh_dc[3 * i + k]);
        for (std::size_t c = 0; c < 3; ++c)
            for (std::size_t k = 0; k < k_count; ++k) put(out, cloud.sh_rest[(i * k_count + k) * 3 + c]);
        put(out, cloud.opacity_logits[i]);
        for (int k = 0; k < (cloud.surfels ? 2 : 3); ++k) put(out, cloud.log_scales[3 * i + k]);
        for (int k = 0; k < 4; ++k) put(out, cloud.rotations[4 * i + k]);
    });
}

}  // namespace mrc::io
