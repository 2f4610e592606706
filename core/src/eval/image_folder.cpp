#include "image_folder.h"

#include "mrc/util/error.h"

#include <algorithm>
#include <filesystem>
#include <set>

namespace mrc::eval::detail {

namespace fs = std::filesystem;

bool isImageFile(const std::string& path) {
    static const std::set<std::string> extensions = {".png", ".jpg",  ".jpeg", ".bmp",
                                                     ".tif", ".tiff", ".webp"};
    std::string e = fs::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extensions.count(e) > 0;
}

std::map<std::string, std::string> imagesByName(const std::string& folder,
                                                std::vector<std::string>& problems) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) throw FileError(folder, "not a folder of images");
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(folder, error)) {
        if (!entry.is_regular_file() || !isImageFile(entry.path().string())) continue;
        const std::string stem = entry.path().stem().string();
        if (files.count(stem)) {
            problems.push_back(folder + ": two images named " + stem + " (" +
                               fs::path(files[stem]).filename().string() + ", " +
                               entry.path().filename().string() + "); " +
                               fs::path(files[stem]).filename().string() + " is used");
            continue;
        }
        files[stem] = entry.path().string();
    }
    if (error) throw FileError(folder, "cannot list the folder: " + error.message());
    return files;
}

}  // namespace mrc::eval::detail
