// Compressed and web splat formats: SPZ (Niantic, Scaniverse), antimatter15 .splat, .ksplat
// (GaussianSplats3D), PlayCanvas compressed PLY (SuperSplat) and SOG (PlayCanvas). Each decodes
// into the GaussianCloud model; counts larger than the file can hold are refused before any
// allocation, and decompression is bounded by what the header declares.
#pragma once

#include "mrc/io/read_report.h"
#include "mrc/model/gaussian_cloud.h"

#include <cstdint>
#include <span>
#include <string>

namespace mrc::io {

// SPZ versions 1-3 (a gzip stream of a 16-byte header and attribute arrays; an uncompressed payload
// is accepted too) and version 4 (32-byte NGSP header, extension records, a table of contents and
// one ZSTD stream per attribute).
//
// Axis convention: the SPZ specification puts coordinates in RUB, and current writers (Niantic's
// library with coordinate-system support, PlayCanvas splat-transform, which wrote the shared biker
// scene: y runs 0..3.2 m, up) follow it for versions 3 and 4; older version 1-2 writers stored PLY's
// RDF axes unchanged. `file_axes` says what the file holds (Unknown = that rule by version); the
// reader converts to RDF, the frame every other splat format here uses, so that one scene loads
// the same from any format. The writer converts back to RUB.
struct SpzReadOptions {
    AxisConvention file_axes = AxisConvention::Unknown;
};
GaussianCloud readSpz(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report,
                      const SpzReadOptions& options = {});
bool looksLikeSpz(std::span<const std::uint8_t> head);

struct SpzWriteOptions {
    int version = 4;           // 3 (gzip) or 4 (ZSTD streams)
    int fractional_bits = 12;  // position precision 2^-12 m; lowered automatically for large scenes
};
void writeSpz(const std::string& path, const GaussianCloud& cloud, const SpzWriteOptions& options = {});

// antimatter15 .splat: 32 bytes per splat (position, linear scale, RGBA, quaternion w x y z as u8),
// no header, no SH.
GaussianCloud readSplat(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report);
void writeSplat(const std::string& path, const GaussianCloud& cloud);

// GaussianSplats3D .ksplat, compression levels 0 (float32), 1 (float16, bucketed positions) and 2
// (as 1, with 8-bit SH); SH up to degree 2.
GaussianCloud readKsplat(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report);
bool looksLikeKsplat(std::span<const std::uint8_t> head, std::size_t file_size);

// PlayCanvas / SuperSplat compressed PLY: a `chunk` element (12 or 18 floats per 256 splats), a
// `vertex` element of packed uint32 (11/10/11 position and scale, 8/8/8/8 colour, 2+10/10/10
// smallest-three rotation) and an optional `sh` element of uint8 f_rest_*.
GaussianCloud readCompressedPly(std::span<const std::uint8_t> bytes, const std::string& path, ReadReport& report);

}  // namespace mrc::io

namespace mrc::io {

// PlayCanvas SOG version 2: meta.json plus lossless WebP textures (means as 16-bit lerp of
// log-transformed positions, smallest-three quaternions, codebook-indexed scales and colours,
// optional palette SH), either bundled in a .sog zip or as a folder with meta.json. Every zip entry
// is read only up to the size the textures need, so a zip bomb is refused.
GaussianCloud readSog(const std::string& path, ReadReport& report);
bool looksLikeSog(std::span<const std::uint8_t> head, const std::string& path);

// Limits on what a SOG bundle may decompress to (one entry, and meta.json).
inline constexpr std::size_t kSogMaxEntryBytes = std::size_t(1) << 30;
inline constexpr std::size_t kSogMaxMetaBytes = std::size_t(16) << 20;

}  // namespace mrc::io
