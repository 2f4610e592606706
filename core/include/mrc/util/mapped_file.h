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

private:
    void release() noexcept;
    std::string path_;
    const std::uint8_t* data_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace mrc
