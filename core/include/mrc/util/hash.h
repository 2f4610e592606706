// Content hashes identify the exact file a registration result was computed from.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace mrc {

// "xxh3-128:<32 hex digits>" of the bytes (XXH3, 128 bit: fast enough to hash a 250 MB file
// in well under a second, collision-safe for identifying files, not a security hash).
std::string contentHash(std::span<const std::uint8_t> bytes);
// Content hash of a file; throws FileError when it cannot be read.
std::string contentHashOfFile(const std::string& path);

}  // namespace mrc
