// The whole of a small text file (a transform, a camera, a result document); throws FileError
// naming the file when it cannot be opened.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace mrc {

std::string readTextFile(const std::string& path);
// The file parsed as JSON; throws FileError naming the file and the byte where it stops being JSON.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace mrc
