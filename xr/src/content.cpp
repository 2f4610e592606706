#include "content.h"

#include "mrc/io/world_import.h"
#include "mrc/registration/result_export.h"

#include <filesystem>

namespace mrc::xr {

Content loadContent(const std::vector<std::string>& reconstructions, const std::string& transform_path, const std::string& scan) {
    Content content;
    Eigen::Matrix4d placement = Eigen::Matrix4d::Identity();
    if (!transform_path.empty()) {
        try {
            placement = registration::readTransformFile(transform_path).matrix();
        } catch (const std::exception& e) {
            content.problems.push_back(std::string("the transform: ") + e.what() + "; the reconstructions are shown unregistered");
        }
    }
    for (const std::string& path : reconstructions) {
        try {
            io::LoadResult loaded = io::loadIntoWorld(path);
            content.reconstructions.push_back({std::filesystem::path(path).filename().string(), path, std::move(loaded.data), placement});
        } catch (const std::exception& e) {
            content.problems.push_back(std::string("left out: ") + e.what());
        }
    }
    if (!scan.empty()) {
        try {
            io::LoadResult loaded = io::loadIntoWorld(scan);
            content.scan.push_back({std::filesystem::path(scan).filename().string(), scan, std::move(loaded.data), Eigen::Matrix4d::Identity()});
        } catch (const std::exception& e) {
            content.problems.push_back(std::string("the scan is left out: ") + e.what());
        }
    }
    return content;
}

}  // namespace mrc::xr
