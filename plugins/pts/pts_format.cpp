#include "pts_format.h"

#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"
#include "mrc/util/mapped_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace mrc::pts {

namespace {

// Splits a line into up to 8 numbers; returns how many, or -1 when a token is not a number.
int parseNumbers(std::string_view line, double (&values)[8]) {
    int count = 0;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == '\r')) ++i;
        if (i >= line.size()) break;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != ',' && line[j] != '\r') ++j;
        if (count == 8) return -1;
        auto [ptr, ec] = std::from_chars(line.data() + i, line.data() + j, values[count]);
        if (ec != std::errc() || ptr != line.data() + j) return -1;
        ++count;
        i = j;
    }
    return count;
}

}  // namespace

PointCloud readPts(const std::string& path, io::ReadReport& report) {
    const MappedFile file(path);
    const std::string_view text(reinterpret_cast<const char*>(file.data()), file.size());
    PointCloud cloud;
    FloatArray intensity;
    std::size_t position = 0;
    std::uint64_t line_number = 0;
    std::uint64_t remaining_in_block = 0;
    int columns = -1;  // fixed by the first point line
    std::size_t dropped = 0;
    auto nextLine = [&](std::string_view& line) {
        if (position >= text.size()) return false;
        const std::size_t end = std::min(text.find('\n', position), text.size());
        line = text.substr(position, end - position);
        position = end + 1;
        ++line_number;
        return true;
    };
    std::string_view line;
    while (nextLine(line)) {
        double values[8];
        const int n = parseNumbers(line, values);
        if (n == 0) continue;  // blank line
        if (n < 0) throw FileError(path, "not a number in '" + std::string(line.substr(0, 60)) + "'", FileLocation::atLine(line_number));
        if (remaining_in_block == 0) {
            if (n != 1 || !(values[0] >= 0) || values[0] != std::floor(values[0]))
                throw FileError(path, "expected a point count line", FileLocation::atLine(line_number));
            remaining_in_block = static_cast<std::uint64_t>(values[0]);
            // Each point line has at least 6 bytes ("0 0 0\n"): a larger count is truncated or hostile.
            if (remaining_in_block > (text.size() - position) / 6 + 1)
                throw FileError(path, "point count " + std::to_string(remaining_in_block) + " is more than the file can hold",
                                FileLocation::atLine(line_number));
            cloud.positions.reserve(cloud.positions.size() + 3 * remaining_in_block);
            continue;
        }
        if (columns < 0) {
            if (n != 3 && n != 4 && n != 6 && n != 7)
                throw FileError(path, "a point line needs 3, 4, 6 or 7 values, found " + std::to_string(n),
                                FileLocation::atLine(line_number));
            columns = n;
        } else if (n != columns) {
            throw FileError(path, "point line has " + std::to_string(n) + " values, earlier ones " + std::to_string(columns),
                            FileLocation::atLine(line_number));
        }
        --remaining_in_block;
        if (!std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2])) {
            ++dropped;
            continue;
        }
        cloud.addPoint(Eigen::Vector3f(static_cast<float>(values[0]), static_cast<float>(values[1]), static_cast<float>(values[2])));
        if (columns == 4 || columns == 7) intensity.push_back(static_cast<float>(values[3]));
        if (columns >= 6)
            for (int k = columns - 3; k < columns; ++k)
                cloud.colors.push_back(static_cast<std::uint8_t>(std::clamp(values[k], 0.0, 255.0)));
    }
    if (remaining_in_block != 0)
        throw FileError(path, "file ends with " + std::to_string(remaining_in_block) + " points of the last block missing",
                        FileLocation::atLine(line_number));
    if (!intensity.empty()) cloud.scalar_fields.push_back({"intensity", std::move(intensity)});
    // The engine's own sentence for this (text_points.cpp), so that the studio shows it translated.
    if (dropped) report.warn(sentence("ReadWarning", "%1: dropped %2 points with NaN or infinite coordinates").with(path, dropped));
    return cloud;
}

void writePts(const std::string& path, const PointCloud& cloud) {
    cloud.validate();
    const ScalarField* intensity = cloud.findScalarField("intensity");
    writeFileAtomically(path, [&](std::ostream& out) {
        out << cloud.size() << "\n";
        char line[160];
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            int length = std::snprintf(line, sizeof line, "%.6f %.6f %.6f", static_cast<double>(cloud.positions[3 * i]),
                                       static_cast<double>(cloud.positions[3 * i + 1]),
                                       static_cast<double>(cloud.positions[3 * i + 2]));
            if (intensity || cloud.hasColors())
                length += std::snprintf(line + length, sizeof line - static_cast<std::size_t>(length), " %g",
                                        intensity ? static_cast<double>(intensity->values[i]) : 0.0);
            if (cloud.hasColors())
                length += std::snprintf(line + length, sizeof line - static_cast<std::size_t>(length), " %u %u %u",
                                        cloud.colors[3 * i], cloud.colors[3 * i + 1], cloud.colors[3 * i + 2]);
            out.write(line, length);
            out.put('\n');
        }
    });
}

}  // namespace mrc::pts
