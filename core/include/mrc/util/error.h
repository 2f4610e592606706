// Errors raised by core. Every error about user data names the file and the place in it, so a
// user can find the problem without a debugger.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace mrc {

// Base of every error core throws on purpose.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Wrong parameter values (negative radius, NaN threshold, ...).
class ParameterError : public Error {
public:
    using Error::Error;
};

// Where in a file a problem is: a byte offset, or an element and its index, or a line.
struct FileLocation {
    std::optional<std::uint64_t> byte_offset;
    std::optional<std::uint64_t> line;        // 1-based
    std::string element;                      // e.g. "vertex"
    std::optional<std::uint64_t> element_index;

    static FileLocation atByte(std::uint64_t offset) { return {offset, {}, {}, {}}; }
    static FileLocation atLine(std::uint64_t line_number) { return {{}, line_number, {}, {}}; }
    static FileLocation atElement(std::string name, std::uint64_t index) {
        return {{}, {}, std::move(name), index};
    }
    std::string describe() const;  // "byte 120", "line 7", "vertex 42"; empty when unknown
};

// A problem with a file: missing, unreadable, truncated, malformed or hostile.
class FileError : public Error {
public:
    FileError(std::string path, std::string problem, FileLocation where = {});
    const std::string& path() const { return path_; }
    const std::string& problem() const { return problem_; }
    const FileLocation& location() const { return location_; }

private:
    std::string path_;
    std::string problem_;
    FileLocation location_;
};

}  // namespace mrc
