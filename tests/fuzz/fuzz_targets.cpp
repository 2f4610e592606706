#include "fuzz_targets.h"

#include "mrc/io/mesh_formats.h"
#include "mrc/io/ply_formats.h"
#include "mrc/io/point_formats.h"
#include "mrc/io/splat_formats.h"
#include "mrc/util/error.h"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <span>
#include <string>

namespace mrc::fuzz {

namespace {

template <typename Read>
int guarded(const std::uint8_t* data, std::size_t size, Read read) {
    io::ReadReport report;
    try {
        auto result = read(std::span<const std::uint8_t>(data, size), report);
        result.validate();  // whatever a parser returns must be internally consistent
    } catch (const Error&) {
        // A clear rejection is the expected answer to bad input.
    }
    return 0;
}

const std::string kPath = "fuzz-input";

}  // namespace

int plyPointCloud(const std::uint8_t* d, std::size_t n) {
    return guarded(d, n, [](auto bytes, auto& report) { return io::readPlyPointCloud(bytes, kPath, report); });
}
int plyGaussians(const std::uint8_t* d, std::size_t n) {
    return guarded(d, n, [](auto bytes, auto& report) { return io::readPlyGaussians(bytes, kPath, report); });
}
int compressedPly(const std::uint8_t* d, std::size_t n) {
    return guarded(d, n, [](auto bytes, auto& report) { return io::readCompressedPly(bytes, kPath, report); });
}
int spz(const std::uint8_t* d, std::size_t n) {
    return guarded(d, n, [](auto bytes, auto& report) { return io::readSpz(bytes, kPath, report); });
}
int splat(const std::uint8_t* d, std::size_t n) {
    return guarded(d, n, [](auto bytes, auto& report) { return io::readSplat(bytes, kPath, report); });
}
int ksplat(const std::uint8_t* d, std::size_t n) {
    return guarded(d, n, [](auto bytes, auto& report) { return io::readKsplat(bytes, kPath, report); });
}
int pcd(const std::uint8_t* d, std::size_t n) {
    return guarded(d, n, [](auto bytes, auto& report) { return io::readPcd(bytes, kPath, report); });
}
int textPoints(const std::uint8_t* d, std::size_t n) {
    return guarded(d, n, [](auto bytes, auto& report) { return io::readTextPoints(bytes, kPath, report); });
}
int questScan(const std::uint8_t* d, std::size_t n) {
    return guarded(d, n, [](auto bytes, auto& report) { return io::readQuestScan(bytes, kPath, report); });
}
namespace {

// Readers that take a path (libzip, our OBJ reader with its MTL): the bytes go to a private
// temporary file with the given ending.
template <typename Read>
int throughFile(const std::uint8_t* d, std::size_t n, const char* suffix, Read read) {
    static thread_local std::string file;
    if (file.empty()) {
        std::string name = std::string("/tmp/mrc-fuzz-XXXXXX") + suffix;
        const int fd = ::mkstemps(name.data(), static_cast<int>(std::strlen(suffix)));
        if (fd >= 0) ::close(fd);
        file = name;
    }
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(d), static_cast<std::streamsize>(n));
    }
    io::ReadReport report;
    try {
        read(file, report).validate();
    } catch (const Error&) {
    }
    return 0;
}

}  // namespace

int sog(const std::uint8_t* d, std::size_t n) {
    return throughFile(d, n, ".sog", [](const std::string& f, io::ReadReport& r) { return io::readSog(f, r); });
}
int obj(const std::uint8_t* d, std::size_t n) {
    return throughFile(d, n, ".obj", [](const std::string& f, io::ReadReport& r) { return io::readObj(f, r); });
}

}  // namespace mrc::fuzz
