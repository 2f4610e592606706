#include "mrc/util/atomic_file.h"

#include "mrc/util/error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>

namespace mrc {

namespace {

std::string temporaryPathFor(const std::string& path) {
    return path + ".tmp-" + std::to_string(::getpid());
}

void syncFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw FileError(path, std::string("cannot reopen to sync: ") + std::strerror(errno));
    const int result = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    if (result != 0) throw FileError(path, std::string("cannot sync to disk: ") + std::strerror(error));
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
    const std::string temporary = temporaryPathFor(path);
    try {
        {
            std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
            if (!stream) throw FileError(path, std::string("cannot create temporary file: ") + std::strerror(errno));
            write(stream);
            stream.flush();
            if (!stream) throw FileError(path, "write failed (disk full?)");
        }
        syncFile(temporary);
        if (std::rename(temporary.c_str(), path.c_str()) != 0)
            throw FileError(path, std::string("cannot replace file: ") + std::strerror(errno));
    } catch (...) {
        std::remove(temporary.c_str());
        throw;
    }
}

void writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes) {
    writeFileAtomically(path, [&](std::ostream& out) {
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    });
}

}  // namespace mrc
