// The whole of a small text file (a transform, a camera, a result document); throws FileError
// naming the file when it cannot be opened.
#pragma once

#include <string>

namespace mrc {

std::string readTextFile(const std::string& path);

}  // namespace mrc
