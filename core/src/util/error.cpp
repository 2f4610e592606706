#include "mrc/util/error.h"

namespace mrc {

std::string FileLocation::describe() const {
    if (byte_offset) return "byte " + std::to_string(*byte_offset);
    if (line) return "line " + std::to_string(*line);
    if (!element.empty() && element_index) return element + " " + std::to_string(*element_index);
    if (!element.empty()) return "element '" + element + "'";
    return {};
}

static std::string formatFileError(const std::string& path, const std::string& problem,
                                   const FileLocation& where) {
    // Built with append: GCC 12 warns falsely (-Wstringop-overflow) on chained operator+ here.
    std::string message = path;
    const std::string place = where.describe();
    if (!place.empty()) message.append(": ").append(place);
    message.append(": ").append(problem);
    return message;
}

FileError::FileError(std::string path, std::string problem, FileLocation where)
    : Error(formatFileError(path, problem, where)),
      path_(std::move(path)),
      problem_(std::move(problem)),
      location_(std::move(where)) {}

}  // namespace mrc
