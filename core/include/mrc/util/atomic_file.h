// Writing user data so that it is never half-written: write to a temporary file in the same folder,
// flush it to disk, then rename over the target (rename is atomic on POSIX file systems).
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <span>
#include <string>

namespace mrc {

// Calls `write` with a stream on a temporary file next to `path`, then fsyncs and renames it to
// `path`. On any failure (exception from `write`, full disk) the temporary file is removed, the old
// file at `path` is untouched, and FileError is thrown.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);
void writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes);

}  // namespace mrc
