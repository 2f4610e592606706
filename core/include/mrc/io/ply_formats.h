// PLY flavours: plain point clouds (any extra property kept as a scalar field) and INRIA-layout
// 3DGS files (INRIA, Nerfstudio splatfacto, gsplat, Postshot, Brush).
#pragma once

#include "mrc/io/ply.h"
#include "mrc/io/read_report.h"
#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"

#include <cstdint>
#include <span>
#include <string>

namespace mrc::io {

enum class PlyContent { PointCloud, Gaussians, CompressedGaussians, Mesh };
// What a PLY header describes, from its element and property names.
PlyContent classifyPly(const ply::Header& header);

// Reads the "vertex" element: x y z required; nx ny nz and red green blue (uchar, or float in 0..1)
// optional; every other scalar property becomes a ScalarField. Points with a non-finite position
// are dropped and reported.
PointCloud readPlyPointCloud(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report);
// The same from a mapped file: a large binary file is read in chunks (see ply::Reader(MappedFile)).
PointCloud readPlyPointCloud(const MappedFile& file, ReadReport& report);

// Reads an INRIA-layout Gaussian PLY: properties by name in any order; SH degree from the count of
// f_rest_* (0, 9, 24, 45; channel-major in the file); Nerfstudio's uchar red green blue instead of
// f_dc_*; a file without scale_2 is a 2D Gaussian (surfel) file. Splats with any non-finite value
// are dropped, zero quaternions replaced by identity, both reported.
GaussianCloud readPlyGaussians(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report);
GaussianCloud readPlyGaussians(const MappedFile& file, ReadReport& report);  // chunked, as above

enum class PlyEncodingChoice { BinaryLittleEndian, Ascii };
// Writers replace the file atomically.
void writePlyPointCloud(const std::string& path, const PointCloud& cloud,
                        PlyEncodingChoice encoding = PlyEncodingChoice::BinaryLittleEndian);
// The INRIA layout: x y z nx ny nz f_dc_0..2 f_rest_* opacity scale_0..2 rot_0..3, all float
// (62 properties at SH degree 3); surfels get scale_0 and scale_1 only.
void writePlyGaussians(const std::string& path, const GaussianCloud& cloud);

}  // namespace mrc::io
