#include "mrc/util/mapped_file.h"

#include "mrc/util/error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mrc {

MappedFile::MappedFile(std::string path) : path_(std::move(path)) {
    const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw FileError(path_, std::string("cannot open: ") + std::strerror(errno));
    struct stat info {};
    if (::fstat(fd, &info) != 0) {
        const int error = errno;
        ::close(fd);
        throw FileError(path_, std::string("cannot stat: ") + std::strerror(error));
    }
    if (!S_ISREG(info.st_mode)) {
        ::close(fd);
        throw FileError(path_, "not a regular file");
    }
    size_ = static_cast<std::size_t>(info.st_size);
    if (size_ > 0) {
        void* mapping = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
        if (mapping == MAP_FAILED) {
            const int error = errno;
            ::close(fd);
            throw FileError(path_, std::string("cannot map: ") + std::strerror(error));
        }
        ::madvise(mapping, size_, MADV_SEQUENTIAL);
        data_ = static_cast<const std::uint8_t*>(mapping);
    }
    descriptor_ = fd;
}

void MappedFile::readAt(std::uint64_t offset, std::uint8_t* out, std::size_t count) const {
    if (offset > size_ || count > size_ - offset)
        throw FileError(path_, "read past the end of the file", FileLocation::atByte(offset));
    while (count > 0) {
        const ssize_t got = ::pread(descriptor_, out, count, static_cast<off_t>(offset));
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0)
            throw FileError(path_, got == 0 ? "the file became shorter while it was read" : std::string("cannot read: ") + std::strerror(errno),
                            FileLocation::atByte(offset));
        out += got;
        offset += static_cast<std::uint64_t>(got);
        count -= static_cast<std::size_t>(got);
    }
}

MappedFile::~MappedFile() { release(); }

MappedFile::MappedFile(MappedFile&& other) noexcept
    : path_(std::move(other.path_)), data_(other.data_), size_(other.size_), descriptor_(other.descriptor_) {
    other.data_ = nullptr;
    other.size_ = 0;
    other.descriptor_ = -1;
}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        release();
        path_ = std::move(other.path_);
        data_ = other.data_;
        size_ = other.size_;
        descriptor_ = other.descriptor_;
        other.data_ = nullptr;
        other.size_ = 0;
        other.descriptor_ = -1;
    }
    return *this;
}

void MappedFile::release() noexcept {
    if (data_) ::munmap(const_cast<std::uint8_t*>(data_), size_);
    if (descriptor_ >= 0) ::close(descriptor_);
    data_ = nullptr;
    size_ = 0;
    descriptor_ = -1;
}

}  // namespace mrc
