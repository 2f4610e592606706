#include "mrc/io/point_formats.h"

#include "sanitize.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"

#include <lzf.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>

namespace mrc::io {

namespace {

struct PcdField {
    std::string name;
    int size = 4;       // bytes per element
    char type = 'F';    // F, U or I
    int count = 1;      // elements
    std::size_t offset = 0;  // in a binary record
};

enum class PcdData { Ascii, Binary, Compressed };

struct PcdHeader {
    std::vector<PcdField> fields;
    std::uint64_t width = 0, height = 1, points = 0;
    PcdData data = PcdData::Ascii;
    std::size_t data_offset = 0;
    std::uint64_t data_line = 0;
    std::size_t record_bytes = 0;
    int find(const std::string& name) const {
        for (std::size_t i = 0; i < fields.size(); ++i)
            if (fields[i].name == name) return static_cast<int>(i);
        return -1;
    }
};

std::vector<std::string> words(std::string_view line) {
    std::vector<std::string> out;
    std::istringstream in{std::string(line)};
    std::string w;
    while (in >> w) out.push_back(w);
    return out;
}

std::uint64_t parseCount(const std::string& text, const std::string& path, std::uint64_t line, const char* what) {
    std::uint64_t value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size())
        throw FileError(path, std::string(what) + " '" + text + "' is not a non-negative integer", FileLocation::atLine(line));
    return value;
}

PcdHeader parsePcdHeader(std::span<const std::uint8_t> bytes, const std::string& path) {
    PcdHeader h;
    std::size_t position = 0;
    std::uint64_t line_number = 0;
    std::vector<std::string> sizes, types, counts;
    bool have_data = false;
    while (!have_data) {
        if (position >= bytes.size() || position > (1u << 20))
            throw FileError(path, "PCD header has no DATA line (truncated?)", FileLocation::atLine(line_number + 1));
        const auto* begin = bytes.data() + position;
        const auto* newline = static_cast<const std::uint8_t*>(std::memchr(begin, '\n', bytes.size() - position));
        const std::size_t length = newline ? static_cast<std::size_t>(newline - begin) : bytes.size() - position;
        std::string_view line(reinterpret_cast<const char*>(begin), length);
        position += length + 1;
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.empty() || line[0] == '#') continue;
        const auto w = words(line);
        if (w.empty()) continue;
        const std::string& key = w[0];
        std::vector<std::string> rest(w.begin() + 1, w.end());
        if (key == "VERSION") continue;
        if (key == "FIELDS") {
            for (const auto& name : rest) h.fields.push_back({name});
        } else if (key == "SIZE") sizes = rest;
        else if (key == "TYPE") types = rest;
        else if (key == "COUNT") counts = rest;
        else if (key == "WIDTH") h.width = parseCount(rest.empty() ? "" : rest[0], path, line_number, "WIDTH");
        else if (key == "HEIGHT") h.height = parseCount(rest.empty() ? "" : rest[0], path, line_number, "HEIGHT");
        else if (key == "VIEWPOINT") continue;
        else if (key == "POINTS") h.points = parseCount(rest.empty() ? "" : rest[0], path, line_number, "POINTS");
        else if (key == "DATA") {
            const std::string mode = rest.empty() ? "" : rest[0];
            if (mode == "ascii") h.data = PcdData::Ascii;
            else if (mode == "binary") h.data = PcdData::Binary;
            else if (mode == "binary_compressed") h.data = PcdData::Compressed;
            else throw FileError(path, "unknown DATA '" + mode + "'", FileLocation::atLine(line_number));
            have_data = true;
        } else {
            throw FileError(path, "unknown PCD header keyword '" + key.substr(0, 40) + "'", FileLocation::atLine(line_number));
        }
    }
    h.data_offset = std::min(position, bytes.size());
    h.data_line = line_number + 1;
    const FileLocation header_place = FileLocation::atLine(1);
    if (h.fields.empty()) throw FileError(path, "PCD header has no FIELDS", header_place);
    if (sizes.size() != h.fields.size() || types.size() != h.fields.size())
        throw FileError(path, "SIZE and TYPE must list one entry per field", header_place);
    if (!counts.empty() && counts.size() != h.fields.size())
        throw FileError(path, "COUNT must list one entry per field", header_place);
    if (h.points == 0) h.points = h.width * h.height;
    std::size_t offset = 0;
    for (std::size_t i = 0; i < h.fields.size(); ++i) {
        PcdField& f = h.fields[i];
        f.size = static_cast<int>(parseCount(sizes[i], path, 1, "SIZE"));
        f.type = types[i].size() == 1 ? types[i][0] : '?';
        f.count = counts.empty() ? 1 : static_cast<int>(std::min<std::uint64_t>(parseCount(counts[i], path, 1, "COUNT"), 1u << 16));
        const bool valid = (f.type == 'F' && (f.size == 4 || f.size == 8)) ||
                           ((f.type == 'U' || f.type == 'I') && (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8));
        if (!valid || f.count < 1)
            throw FileError(path, "field '" + f.name + "' has an unsupported SIZE/TYPE/COUNT", header_place);
        f.offset = offset;
        offset += static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count);
    }
    h.record_bytes = offset;
    if (h.find("x") < 0 || h.find("y") < 0 || h.find("z") < 0)
        throw FileError(path, "PCD file has no x, y, z fields", header_place);
    return h;
}

double loadScalar(const std::uint8_t* p, const PcdField& f) {
    switch (f.type) {
        case 'F':
            if (f.size == 4) { float v; std::memcpy(&v, p, 4); return v; }
            { double v; std::memcpy(&v, p, 8); return v; }
        case 'U':
            switch (f.size) {
                case 1: return *p;
                case 2: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
                case 4: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
                default: { std::uint64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
            }
        default:
            switch (f.size) {
                case 1: return static_cast<std::int8_t>(*p);
                case 2: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
                case 4: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
                default: { std::int64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
            }
    }
}

// Where each field's values go once decoded to doubles.
struct PcdSinks {
    std::vector<std::vector<std::pair<float*, std::size_t>>> per_element;  // [field][element] -> (base, stride)
    int rgb_field = -1;
    std::vector<std::uint32_t> packed_rgb;
};

std::uint32_t packedColour(const std::uint8_t* p, const PcdField& f) {
    std::uint32_t bits = 0;
    if (f.size == 4) std::memcpy(&bits, p, 4);
    return bits;
}

}  // namespace

bool looksLikePcd(std::span<const std::uint8_t> head) {
    const std::string text(reinterpret_cast<const char*>(head.data()), std::min<std::size_t>(head.size(), 1024));
    return text.find("\nFIELDS ") != std::string::npos && text.find("DATA ") != std::string::npos &&
           (text.rfind("# .PCD", 0) == 0 || text.rfind("VERSION", 0) == 0 || text.find("\nVERSION") != std::string::npos);
}

PointCloud readPcd(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report) {
    const PcdHeader h = parsePcdHeader(bytes, path);
    const std::size_t available = bytes.size() - h.data_offset;
    const std::uint64_t n = h.points;
    // Refuse counts the file cannot hold before allocating anything for them.
    const std::uint64_t min_bytes_per_point = h.data == PcdData::Ascii ? 2 * h.fields.size() - 1 : h.record_bytes;
    if (h.data != PcdData::Compressed && n > 0 && n > (available + 1) / std::max<std::uint64_t>(1, min_bytes_per_point))
        throw FileError(path, "POINTS " + std::to_string(n) + " is more than the " + std::to_string(available) +
                                  " data bytes can hold (truncated?)",
                        FileLocation::atByte(h.data_offset));

    PointCloud cloud;
    cloud.positions.resize(3 * n);
    PcdSinks sinks;
    sinks.per_element.resize(h.fields.size());
    const int normal_x = h.find("normal_x"), normal_y = h.find("normal_y"), normal_z = h.find("normal_z");
    const bool normals = normal_x >= 0 && normal_y >= 0 && normal_z >= 0;
    if (normals) cloud.normals.resize(3 * n);
    int rgb = h.find("rgb");
    if (rgb < 0) rgb = h.find("rgba");
    if (rgb >= 0 && h.fields[static_cast<std::size_t>(rgb)].size == 4) {
        sinks.rgb_field = rgb;
        sinks.packed_rgb.resize(n);
        cloud.colors.resize(3 * n);
    }
    std::size_t scalar_count = 0;
    for (const auto& f : h.fields) scalar_count += static_cast<std::size_t>(f.count);
    cloud.scalar_fields.reserve(scalar_count);
    for (std::size_t i = 0; i < h.fields.size(); ++i) {
        const PcdField& f = h.fields[i];
        auto& sink = sinks.per_element[i];
        const int index = static_cast<int>(i);
        if (f.name == "x") sink = {{cloud.positions.data(), 3}};
        else if (f.name == "y") sink = {{cloud.positions.data() + 1, 3}};
        else if (f.name == "z") sink = {{cloud.positions.data() + 2, 3}};
        else if (normals && index == normal_x) sink = {{cloud.normals.data(), 3}};
        else if (normals && index == normal_y) sink = {{cloud.normals.data() + 1, 3}};
        else if (normals && index == normal_z) sink = {{cloud.normals.data() + 2, 3}};
        else if (index == sinks.rgb_field) sink = {};
        else if (f.name == "_") sink = std::vector<std::pair<float*, std::size_t>>(static_cast<std::size_t>(f.count), {nullptr, 0});  // padding
        else {
            for (int e = 0; e < f.count; ++e) {
                cloud.scalar_fields.push_back({f.count == 1 ? f.name : f.name + "_" + std::to_string(e), FloatArray(n)});
                sink.push_back({cloud.scalar_fields.back().values.data(), 1});
            }
        }
        if (sink.size() < static_cast<std::size_t>(f.count) && index != sinks.rgb_field)
            sink.resize(static_cast<std::size_t>(f.count), {nullptr, 0});  // extra elements of x/y/z... ignored
    }
    auto store = [&](std::size_t field, std::size_t element, std::uint64_t i, double value) {
        const auto& target = sinks.per_element[field];
        if (element < target.size() && target[element].first) target[element].first[i * target[element].second] = static_cast<float>(value);
    };

    if (h.data == PcdData::Ascii) {
        std::size_t position = h.data_offset;
        std::uint64_t line = h.data_line;
        const char* text = reinterpret_cast<const char*>(bytes.data());
        auto nextToken = [&](std::uint64_t point) -> std::string_view {
            while (position < bytes.size() && (text[position] == ' ' || text[position] == '\t' || text[position] == '\r' ||
                                               text[position] == '\n')) {
                if (text[position] == '\n') ++line;
                ++position;
            }
            if (position >= bytes.size())
                throw FileError(path, "file ends at point " + std::to_string(point) + " of " + std::to_string(n) + " (truncated)",
                                FileLocation::atLine(line));
            const std::size_t start = position;
            while (position < bytes.size() && text[position] != ' ' && text[position] != '\t' && text[position] != '\r' &&
                   text[position] != '\n')
                ++position;
            return {text + start, position - start};
        };
        for (std::uint64_t i = 0; i < n; ++i)
            for (std::size_t fi = 0; fi < h.fields.size(); ++fi)
                for (int e = 0; e < h.fields[fi].count; ++e) {
                    const std::string_view token = nextToken(i);
                    double value = 0;
                    auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
                    if ((ec != std::errc() && ec != std::errc::result_out_of_range) || ptr != token.data() + token.size())
                        throw FileError(path, "'" + std::string(token.substr(0, 40)) + "' is not a number (point " +
                                                  std::to_string(i) + ", field " + h.fields[fi].name + ")",
                                        FileLocation::atLine(line));
                    if (static_cast<int>(fi) == sinks.rgb_field) {
                        // ASCII rgb is the packed integer, or the float whose bits hold it.
                        float as_float = static_cast<float>(value);
                        std::uint32_t bits;
                        std::memcpy(&bits, &as_float, 4);
                        sinks.packed_rgb[i] = (value == std::floor(value) && value >= 0 && value < 16777216.0 * 256)
                                                  ? static_cast<std::uint32_t>(value)
                                                  : bits;
                    } else {
                        store(fi, static_cast<std::size_t>(e), i, value);
                    }
                }
    } else {
        std::vector<std::uint8_t> decompressed;
        const std::uint8_t* data = bytes.data() + h.data_offset;
        bool column_major = false;
        if (h.data == PcdData::Compressed) {
            if (available < 8) throw FileError(path, "binary_compressed data has no size header", FileLocation::atByte(h.data_offset));
            std::uint32_t compressed_size, raw_size;
            std::memcpy(&compressed_size, data, 4);
            std::memcpy(&raw_size, data + 4, 4);
            if (compressed_size > available - 8)
                throw FileError(path, "compressed block of " + std::to_string(compressed_size) + " bytes runs past the end (truncated)",
                                FileLocation::atByte(h.data_offset));
            if (static_cast<std::uint64_t>(raw_size) != n * h.record_bytes)
                throw FileError(path, "decompressed size " + std::to_string(raw_size) + " does not match " + std::to_string(n) +
                                          " points of " + std::to_string(h.record_bytes) + " bytes",
                                FileLocation::atByte(h.data_offset + 4));
            decompressed.resize(raw_size);
            if (raw_size > 0 &&
                lzf_decompress(data + 8, compressed_size, decompressed.data(), raw_size) != raw_size)
                throw FileError(path, "corrupt LZF block", FileLocation::atByte(h.data_offset + 8));
            data = decompressed.data();
            column_major = true;
        }
        for (std::size_t fi = 0; fi < h.fields.size(); ++fi) {
            const PcdField& f = h.fields[fi];
            // Column-major (compressed): all of field fi's elements for every point, in turn.
            const std::size_t column_base = column_major ? n * f.offset : f.offset;
            for (std::uint64_t i = 0; i < n; ++i)
                for (int e = 0; e < f.count; ++e) {
                    const std::uint8_t* p = column_major
                                                ? data + column_base + (i * static_cast<std::size_t>(f.count) + static_cast<std::size_t>(e)) * static_cast<std::size_t>(f.size)
                                                : data + i * h.record_bytes + column_base + static_cast<std::size_t>(e) * static_cast<std::size_t>(f.size);
                    if (static_cast<int>(fi) == sinks.rgb_field) sinks.packed_rgb[i] = packedColour(p, f);
                    else store(fi, static_cast<std::size_t>(e), i, loadScalar(p, f));
                }
        }
    }
    for (std::uint64_t i = 0; i < sinks.packed_rgb.size(); ++i) {
        const std::uint32_t c = sinks.packed_rgb[i];
        cloud.colors[3 * i] = (c >> 16) & 0xff;
        cloud.colors[3 * i + 1] = (c >> 8) & 0xff;
        cloud.colors[3 * i + 2] = c & 0xff;
    }
    dropNonFinitePoints(cloud, path, "point", report);
    return cloud;
}

void writePcd(const std::string& path, const PointCloud& cloud, PcdEncoding encoding) {
    cloud.validate();
    const std::size_t n = cloud.size();
    struct Column {
        std::string name;
        std::function<float(std::size_t)> value;
        bool packed_rgb = false;
    };
    std::vector<Column> columns = {{"x", [&](std::size_t i) { return cloud.positions[3 * i]; }},
                                   {"y", [&](std::size_t i) { return cloud.positions[3 * i + 1]; }},
                                   {"z", [&](std::size_t i) { return cloud.positions[3 * i + 2]; }}};
    if (cloud.hasColors())
        columns.push_back({"rgb", [&](std::size_t i) {
                               const std::uint32_t c = (std::uint32_t(cloud.colors[3 * i]) << 16) |
                                                       (std::uint32_t(cloud.colors[3 * i + 1]) << 8) | cloud.colors[3 * i + 2];
                               float f;
                               std::memcpy(&f, &c, 4);
                               return f;
                           },
                           true});
    if (cloud.hasNormals())
        for (int k = 0; k < 3; ++k)
            columns.push_back({std::string("normal_") + "xyz"[k], [&, k](std::size_t i) { return cloud.normals[3 * i + k]; }});
    for (const auto& field : cloud.scalar_fields)
        columns.push_back({field.name, [&field](std::size_t i) { return field.values[i]; }});

    std::ostringstream header;
    header << "# .PCD v0.7 - Point Cloud Data file format (written by MR-Compare Studio)\nVERSION 0.7\nFIELDS";
    for (const auto& c : columns) header << ' ' << c.name;
    header << "\nSIZE";
    for (std::size_t i = 0; i < columns.size(); ++i) header << " 4";
    header << "\nTYPE";
    for (const auto& c : columns) header << (c.packed_rgb ? " U" : " F");
    header << "\nCOUNT";
    for (std::size_t i = 0; i < columns.size(); ++i) header << " 1";
    header << "\nWIDTH " << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA "
           << (encoding == PcdEncoding::Ascii ? "ascii" : encoding == PcdEncoding::Binary ? "binary" : "binary_compressed")
           << "\n";
    writeFileAtomically(path, [&](std::ostream& out) {
        out << header.str();
        if (encoding == PcdEncoding::Ascii) {
            char buffer[32];
            for (std::size_t i = 0; i < n; ++i) {
                for (std::size_t c = 0; c < columns.size(); ++c) {
                    const float v = columns[c].value(i);
                    int length;
                    if (columns[c].packed_rgb) {
                        std::uint32_t bits;
                        std::memcpy(&bits, &v, 4);
                        length = std::snprintf(buffer, sizeof buffer, "%u", bits);
                    } else {
                        length = std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(v));
                    }
                    if (c) out.put(' ');
                    out.write(buffer, length);
                }
                out.put('\n');
            }
            return;
        }
        const std::size_t record = 4 * columns.size();
        std::vector<std::uint8_t> data(n * record);
        for (std::size_t c = 0; c < columns.size(); ++c)
            for (std::size_t i = 0; i < n; ++i) {
                const float v = columns[c].value(i);
                // binary: row-major records; binary_compressed: column-major before compression.
                const std::size_t at = encoding == PcdEncoding::Binary ? i * record + 4 * c : (c * n + i) * 4;
                std::memcpy(&data[at], &v, 4);
            }
        if (encoding == PcdEncoding::Binary) {
            out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
            return;
        }
        std::vector<std::uint8_t> compressed(data.size() + data.size() / 16 + 64);
        unsigned int size = data.empty() ? 0
                                         : lzf_compress(data.data(), static_cast<unsigned int>(data.size()), compressed.data(),
                                                        static_cast<unsigned int>(compressed.size()));
        if (!data.empty() && size == 0) throw Error("PCD writer: LZF compression failed");
        const std::uint32_t sizes[2] = {size, static_cast<std::uint32_t>(data.size())};
        out.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
        out.write(reinterpret_cast<const char*>(compressed.data()), size);
    });
}

}  // namespace mrc::io
