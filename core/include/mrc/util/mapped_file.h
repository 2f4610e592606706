// Read-only view of a whole file, memory-mapped so a 250 MB splat file is parsed straight from the
// page cache without an extra copy.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace mrc {

class MappedFile {
public:
    // Throws FileError naming the path when the file is missing, a directory, or unreadable.
    explicit MappedFile(std::string path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;

    const std::string& path() const { return path_; }
    std::size_t size() const { return size_; }
    const std::uint8_t* data() const { return data_; }
    std::span<const std::uint8_t> bytes() const { return {data_, size_}; }

    // Copies bytes [offset, offset + count) of the file into `out` with pread, the same bytes as
    // the mapping shows. A reader that streams a large file through one reused buffer this way
    // avoids a page fault per 4 KiB of mapping: on this project's virtual machine those cost
    // 1.7 µs each, 107 ms to touch a 248 MB mapping, against 15-17 ms to pread it (2 threads).
    // Safe to call from several threads at once. Throws FileError with the offset on failure or
    // when the file has become shorter.
    void readAt(std::uint64_t offset, std::uint8_t* out, std::size_t count) const;

private:
    void release() noexcept;
    std::string path_;
    const std::uint8_t* data_ = nullptr;
    std::size_t size_ = 0;
    int descriptor_ = -1;  // kept open for readAt
};

}  // namespace mrc
