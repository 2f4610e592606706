#include "mrc/util/hash.h"

#include "mrc/util/mapped_file.h"

#include <xxhash.h>

#include <cstdio>

namespace mrc {

std::string contentHash(std::span<const std::uint8_t> bytes) {
    const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
    char hex[33];
    std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                  static_cast<unsigned long long>(h.low64));
    return std::string("xxh3-128:") + hex;
}

std::string contentHashOfFile(const std::string& path) { return contentHash(MappedFile(path).bytes()); }

}  // namespace mrc
