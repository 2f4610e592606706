// XYZ / CSV / TXT point lists and the MR-Compare Quest scan dump.
#include "mrc/io/point_formats.h"

#include "sanitize.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>

namespace mrc::io {

namespace {

bool isSeparator(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; }

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSeparator(line[i])) ++i;
        std::size_t j = i;
        while (j < line.size() && !isSeparator(line[j])) ++j;
        if (j > i) fields.push_back(line.substr(i, j - i));
        i = j;
    }
    return fields;
}

bool parseNumber(std::string_view token, double& value) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && ptr == token.data() + token.size();
}

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    // Strip quotes CSV writers put around names.
    out.erase(std::remove(out.begin(), out.end(), '"'), out.end());
    return out;
}

enum class Role { X, Y, Z, R, G, B, NX, NY, NZ, Scalar };

Role roleOf(const std::string& name) {
    static const std::pair<const char*, Role> kNames[] = {
        {"x", Role::X},   {"y", Role::Y},   {"z", Role::Z},      {"r", Role::R},        {"red", Role::R},
        {"g", Role::G},   {"green", Role::G}, {"b", Role::B},    {"blue", Role::B},     {"nx", Role::NX},
        {"ny", Role::NY}, {"nz", Role::NZ}, {"normal_x", Role::NX}, {"normal_y", Role::NY}, {"normal_z", Role::NZ}};
    for (const auto& [n, role] : kNames)
        if (name == n) return role;
    return Role::Scalar;
}

std::vector<std::string> defaultColumns(std::size_t count) {
    switch (count) {
        case 3: return {"x", "y", "z"};
        case 4: return {"x", "y", "z", "intensity"};
        case 6: return {"x", "y", "z", "r", "g", "b"};
        case 7: return {"x", "y", "z", "intensity", "r", "g", "b"};
        case 9: return {"x", "y", "z", "r", "g", "b", "nx", "ny", "nz"};
        default: return {};
    }
}

}  // namespace

PointCloud readTextPoints(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report) {
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    std::vector<std::string> names;
    std::vector<Role> roles;
    std::vector<double> row;
    std::vector<double> colour_values;
    PointCloud cloud;
    std::size_t position = 0, dropped = 0;
    std::uint64_t line_number = 0;
    bool has_colour = false, has_normals = false, headerless_four = false;
    while (position < text.size()) {
        const std::size_t end = std::min(text.find('\n', position), text.size());
        std::string_view line = text.substr(position, end - position);
        position = end + 1;
        ++line_number;
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.remove_prefix(1);
        if (line.empty() || line[0] == '#' || line.rfind("//", 0) == 0) continue;
        const auto fields = splitFields(line);
        if (fields.empty()) continue;
        if (roles.empty()) {
            double probe;
            const bool header = !parseNumber(fields[0], probe);
            if (header) {
                for (const auto& f : fields) names.push_back(lower(f));
            } else {
                names = defaultColumns(fields.size());
                if (fields.size() == 8)
                    throw FileError(path, "8 columns without a header: this looks like a TUM trajectory "
                                          "(t tx ty tz qx qy qz qw), not a point list",
                                    FileLocation::atLine(line_number));
                if (names.empty())
                    throw FileError(path, std::to_string(fields.size()) +
                                              " columns without a header line: add one naming the columns (x y z ...)",
                                    FileLocation::atLine(line_number));
                headerless_four = fields.size() == 4;
            }
            for (const auto& name : names) roles.push_back(roleOf(name));
            for (Role r : {Role::X, Role::Y, Role::Z})
                if (std::find(roles.begin(), roles.end(), r) == roles.end())
                    throw FileError(path, "no x, y and z columns", FileLocation::atLine(line_number));
            has_colour = std::find(roles.begin(), roles.end(), Role::R) != roles.end() &&
                         std::find(roles.begin(), roles.end(), Role::G) != roles.end() &&
                         std::find(roles.begin(), roles.end(), Role::B) != roles.end();
            has_normals = std::find(roles.begin(), roles.end(), Role::NX) != roles.end() &&
                          std::find(roles.begin(), roles.end(), Role::NY) != roles.end() &&
                          std::find(roles.begin(), roles.end(), Role::NZ) != roles.end();
            for (std::size_t c = 0; c < roles.size(); ++c)
                if (roles[c] == Role::Scalar) cloud.scalar_fields.push_back({names[c], {}});
            if (header) continue;
        }
        if (fields.size() != roles.size())
            throw FileError(path, "line has " + std::to_string(fields.size()) + " values, expected " +
                                      std::to_string(roles.size()),
                            FileLocation::atLine(line_number));
        row.assign(fields.size(), 0.0);
        for (std::size_t c = 0; c < fields.size(); ++c)
            if (!parseNumber(fields[c], row[c]))
                throw FileError(path, "'" + std::string(fields[c].substr(0, 40)) + "' is not a number",
                                FileLocation::atLine(line_number));
        double xyz[3] = {0, 0, 0}, rgb[3] = {0, 0, 0}, n[3] = {0, 0, 0};
        std::size_t scalar = 0;
        for (std::size_t c = 0; c < roles.size(); ++c) switch (roles[c]) {
                case Role::X: xyz[0] = row[c]; break;
                case Role::Y: xyz[1] = row[c]; break;
                case Role::Z: xyz[2] = row[c]; break;
                case Role::R: rgb[0] = row[c]; break;
                case Role::G: rgb[1] = row[c]; break;
                case Role::B: rgb[2] = row[c]; break;
                case Role::NX: n[0] = row[c]; break;
                case Role::NY: n[1] = row[c]; break;
                case Role::NZ: n[2] = row[c]; break;
                case Role::Scalar: cloud.scalar_fields[scalar++].values.push_back(static_cast<float>(row[c])); break;
            }
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
            ++dropped;
            for (auto& f : cloud.scalar_fields) f.values.pop_back();
            continue;
        }
        cloud.addPoint(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]).cast<float>());
        if (has_colour) colour_values.insert(colour_values.end(), rgb, rgb + 3);
        if (has_normals)
            for (double v : n) cloud.normals.push_back(static_cast<float>(v));
    }
    if (roles.empty()) throw FileError(path, "no points in the file");
    // Four rows of four numbers ending in 0 0 0 1 is a transform matrix, not four points.
    if (headerless_four && cloud.size() == 4 && cloud.positions[9] == 0 && cloud.positions[10] == 0 &&
        cloud.positions[11] == 0 && cloud.scalar_fields[0].values[3] == 1)
        throw FileError(path, "this is a 4x4 transform matrix (last row 0 0 0 1), not a point list");
    if (has_colour) {
        const bool unit_range = std::all_of(colour_values.begin(), colour_values.end(), [](double v) { return v <= 1.0; });
        const double scale = unit_range ? 255.0 : 1.0;
        cloud.colors.reserve(colour_values.size());
        for (double v : colour_values)
            cloud.colors.push_back(static_cast<std::uint8_t>(std::clamp(std::lround(v * scale), 0l, 255l)));
    }
    if (dropped) report.warn(sentence("ReadWarning", "%1: dropped %2 points with NaN or infinite coordinates").with(path, dropped));
    return cloud;
}

void writeTextPoints(const std::string& path, const PointCloud& cloud, char separator) {
    cloud.validate();
    writeFileAtomically(path, [&](std::ostream& out) {
        out << "x" << separator << "y" << separator << "z";
        if (cloud.hasColors()) out << separator << "r" << separator << "g" << separator << "b";
        if (cloud.hasNormals()) out << separator << "nx" << separator << "ny" << separator << "nz";
        for (const auto& f : cloud.scalar_fields) out << separator << f.name;
        out << "\n";
        char buffer[32];
        auto number = [&](double v) {
            const int length = std::snprintf(buffer, sizeof buffer, "%.9g", v);
            out.write(buffer, length);
        };
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            for (int k = 0; k < 3; ++k) {
                if (k) out.put(separator);
                number(cloud.positions[3 * i + k]);
            }
            if (cloud.hasColors())
                for (int k = 0; k < 3; ++k) out << separator << static_cast<int>(cloud.colors[3 * i + k]);
            if (cloud.hasNormals())
                for (int k = 0; k < 3; ++k) {
                    out.put(separator);
                    number(cloud.normals[3 * i + k]);
                }
            for (const auto& f : cloud.scalar_fields) {
                out.put(separator);
                number(f.values[i]);
            }
            out.put('\n');
        }
    });
}

bool looksLikeQuestScan(std::span<const std::uint8_t> head, std::size_t file_size) {
    if (head.size() < 4 || file_size < 4) return false;
    std::int32_t count;
    std::memcpy(&count, head.data(), 4);
    return count >= 0 && static_cast<std::uint64_t>(count) * 12 + 4 == file_size;
}

PointCloud readQuestScan(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report,
                         bool from_unity) {
    if (bytes.size() < 4) throw FileError(path, "shorter than the 4-byte point count", FileLocation::atByte(0));
    std::int32_t count;
    std::memcpy(&count, bytes.data(), 4);
    if (count < 0) throw FileError(path, "negative point count", FileLocation::atByte(0));
    const std::uint64_t needed = 4 + 12ull * static_cast<std::uint64_t>(count);
    if (needed > bytes.size())
        throw FileError(path, "header says " + std::to_string(count) + " points (" + std::to_string(needed) +
                                  " bytes) but the file has " + std::to_string(bytes.size()) + " (truncated)",
                        FileLocation::atByte(bytes.size()));
    if (needed < bytes.size()) report.warn(sentence("ReadWarning", "%1: %2 trailing bytes ignored").with(path, bytes.size() - needed));
    PointCloud cloud;
    cloud.positions.resize(3 * static_cast<std::size_t>(count));
    std::memcpy(cloud.positions.data(), bytes.data() + 4, 12 * static_cast<std::size_t>(count));
    if (from_unity)
        for (std::size_t i = 0; i < cloud.size(); ++i) cloud.positions[3 * i + 2] = -cloud.positions[3 * i + 2];
    dropNonFinitePoints(cloud, path, "point", report);
    return cloud;
}

void writeQuestScan(const std::string& path, const PointCloud& cloud, bool to_unity) {
    cloud.validate();
    if (cloud.size() > 0x7fffffff) throw ParameterError("the Quest scan format holds at most 2^31 - 1 points");
    std::vector<std::uint8_t> out(4 + 12 * cloud.size());
    const std::int32_t count = static_cast<std::int32_t>(cloud.size());
    std::memcpy(out.data(), &count, 4);
    std::memcpy(out.data() + 4, cloud.positions.data(), 12 * cloud.size());
    if (to_unity)
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            float z;
            std::memcpy(&z, out.data() + 4 + 12 * i + 8, 4);
            z = -z;
            std::memcpy(out.data() + 4 + 12 * i + 8, &z, 4);
        }
    writeFileAtomically(path, out);
}

}  // namespace mrc::io
