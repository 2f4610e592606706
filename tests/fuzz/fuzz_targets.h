// Fuzz targets: each feeds arbitrary bytes to one parser. A parser may reject input only by
// throwing mrc::Error (FileError, ParameterError); anything else (a crash, a sanitizer report, an
// uncaught std::exception such as bad_alloc from an unchecked count) is a bug.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mrc::fuzz {

using Target = int (*)(const std::uint8_t* data, std::size_t size);

int plyPointCloud(const std::uint8_t* data, std::size_t size);
int plyGaussians(const std::uint8_t* data, std::size_t size);
int compressedPly(const std::uint8_t* data, std::size_t size);
int spz(const std::uint8_t* data, std::size_t size);
int splat(const std::uint8_t* data, std::size_t size);
int ksplat(const std::uint8_t* data, std::size_t size);
int pcd(const std::uint8_t* data, std::size_t size);
int textPoints(const std::uint8_t* data, std::size_t size);
int questScan(const std::uint8_t* data, std::size_t size);
int sog(const std::uint8_t* data, std::size_t size);
int obj(const std::uint8_t* data, std::size_t size);

struct NamedTarget {
    const char* name;
    Target run;
};
inline constexpr NamedTarget kTargets[] = {
    {"ply_point_cloud", plyPointCloud}, {"ply_gaussians", plyGaussians}, {"compressed_ply", compressedPly},
    {"spz", spz},                       {"splat", splat},                {"ksplat", ksplat},
    {"pcd", pcd},                       {"text_points", textPoints},     {"quest_scan", questScan},
    {"sog", sog},                       {"obj", obj},
};

}  // namespace mrc::fuzz
