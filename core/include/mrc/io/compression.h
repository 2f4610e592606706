// Bounded decompression: a corrupt or hostile stream (a "zip bomb") can never make us allocate more
// than the caller allows, and every failure names the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrc::io {

// Inflates a gzip (or zlib) stream. Throws FileError when the stream is corrupt or truncated, or
// when its output would exceed `max_output_bytes` — unless `prefix_only`, which returns the first
// `max_output_bytes` bytes (to read a header before the full size is known).
std::vector<std::uint8_t> gunzip(std::span<const std::uint8_t> compressed, std::size_t max_output_bytes,
                                 const std::string& path, bool prefix_only = false);

bool isGzip(std::span<const std::uint8_t> bytes);

// Decompresses one ZSTD frame whose decompressed size must be exactly `expected_bytes`.
// `stream_offset` is where the frame starts in the file (for error messages).
std::vector<std::uint8_t> zstdDecompress(std::span<const std::uint8_t> compressed, std::size_t expected_bytes,
                                         const std::string& path, std::uint64_t stream_offset);

std::vector<std::uint8_t> gzip(std::span<const std::uint8_t> data, int level = 6);
std::vector<std::uint8_t> zstdCompress(std::span<const std::uint8_t> data, int level = 12);

}  // namespace mrc::io
