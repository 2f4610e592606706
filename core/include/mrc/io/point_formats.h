// Point-cloud scan formats besides PLY: PCD v0.7 (PCL), XYZ/CSV text, and MR-Compare's Quest scan
// format.
#pragma once

#include "mrc/io/read_report.h"
#include "mrc/model/point_cloud.h"

#include <cstdint>
#include <span>
#include <string>

namespace mrc::io {

// PCD v0.7: DATA ascii, binary or binary_compressed (LZF, fields stored column by column). x y z
// required; normal_x/y/z become normals; rgb / rgba (packed in a float or uint32) become colours;
// every other field (each element of a COUNT > 1 field) becomes a scalar field.
PointCloud readPcd(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report);
bool looksLikePcd(std::span<const std::uint8_t> head);
enum class PcdEncoding { Ascii, Binary, BinaryCompressed };
void writePcd(const std::string& path, const PointCloud& cloud, PcdEncoding encoding = PcdEncoding::Binary);

// Text points, one a line, separated by spaces, tabs, commas or semicolons; '#' and '//' lines are
// comments. A first line of names (x,y,z,r,g,b,nx,ny,nz,intensity, ...) maps columns by name;
// without one: 3 columns x y z; 4 x y z intensity; 6 x y z r g b; 7 x y z intensity r g b;
// 9 x y z r g b nx ny nz (colours 0..255, or 0..1 when every colour value is at most 1).
PointCloud readTextPoints(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report);
void writeTextPoints(const std::string& path, const PointCloud& cloud, char separator = ' ');

// MR-Compare's Quest 3 scan dump: int32 point count, then float32 x y z per point, relative to the
// spatial anchor, in Unity's left-handed y-up axes. With `from_unity` the points are converted to
// the right-handed y-up frame (z negated), as everything else in the scene is.
PointCloud readQuestScan(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report,
                         bool from_unity = true);
bool looksLikeQuestScan(std::span<const std::uint8_t> head, std::size_t file_size);
void writeQuestScan(const std::string& path, const PointCloud& cloud, bool to_unity = true);

}  // namespace mrc::io
