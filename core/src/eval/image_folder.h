// A folder of images by name without extension (view07.png and view07.jpg are one name): how the
// evaluation commands pair images, renders and masks. Shared by eval visual and eval aruco.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace mrc::eval::detail {

bool isImageFile(const std::string& path);  // an extension OpenCV reads (png, jpg, ...), any case

// Name -> path; a second file of one name is a line in `problems` (the first is used). Throws
// FileError when the folder is missing or cannot be listed.
std::map<std::string, std::string> imagesByName(const std::string& folder, std::vector<std::string>& problems);

}  // namespace mrc::eval::detail
