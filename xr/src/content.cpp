#include "content.h"

#include "mrc/io/load.h"
#include "mrc/io/world_import.h"
#include "mrc/model/apply_transform.h"
#include "mrc/document/registration_document.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mrc::xr {

Content loadContent(const std::vector<std::string>& reconstructions, const std::string& transform_path, const std::string& scan) {
    Content content;
    Eigen::Matrix4d placement = Eigen::Matrix4d::Identity();
    if (!transform_path.empty()) {
        try {
            placement = document::readTransformFile(transform_path).matrix();
            std::ifstream in(transform_path);
            const nlohmann::json document = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
            if (document.is_object()) {
                const auto anchor = document::anchorFromDocument(document);
                if (anchor.kind == "spatial_anchor") content.anchor_uuid = anchor.uuid;
            }
        } catch (const std::exception& e) {
            content.problems.push_back(std::string("the transform: ") + e.what() + "; the reconstructions are shown unregistered");
        }
    }
    for (const std::string& path : reconstructions) {
        try {
            io::LoadResult loaded = io::loadIntoWorld(path);
            content.reconstructions.push_back({std::filesystem::path(path).filename().string(), path, std::make_shared<const AssetData>(std::move(loaded.data)), placement});
        } catch (const std::exception& e) {
            content.problems.push_back(std::string("left out: ") + e.what());
        }
    }
    if (!scan.empty()) {
        try {
            io::LoadResult loaded = io::loadIntoWorld(scan);
            content.scan.push_back({std::filesystem::path(scan).filename().string(), scan, std::make_shared<const AssetData>(std::move(loaded.data)),
                                    Eigen::Matrix4d::Identity()});
        } catch (const std::exception& e) {
            content.problems.push_back(std::string("the scan is left out: ") + e.what());
        }
    }
    return content;
}

namespace {

nlohmann::json readProject(const std::string& project_path) {
    std::ifstream in(project_path);
    if (!in) throw std::runtime_error(project_path + ": cannot open the project");
    const nlohmann::json project = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (project.is_discarded() || !project.is_object() || project.value("schema", "") != "mrcompare.project/1")
        throw std::runtime_error(project_path + ": not an MR-Compare project (schema mrcompare.project/1)");
    return project;
}

// The scan: the selected run's target, else the last run's; -1 without runs.
int scanIndex(const nlohmann::json& project) {
    const auto& runs = project.value("runs", nlohmann::json::array());
    if (!runs.is_array() || runs.empty()) return -1;
    const auto selected = project.value("selected_run", nlohmann::json());
    nlohmann::json run = runs.back();
    if (selected.is_number_integer() && selected.get<int>() >= 0 && selected.get<std::size_t>() < runs.size()) run = runs[selected.get<std::size_t>()];
    return run.value("target", -1);
}

// An asset's file: its relative_path below the project's folder when that file is there (a moved
// project with its data), else its path.
std::string assetFile(const nlohmann::json& asset, const std::filesystem::path& folder) {
    if (asset.contains("relative_path") && asset["relative_path"].is_string()) {
        const auto relative = folder / asset["relative_path"].get<std::string>();
        if (std::filesystem::exists(relative)) return relative.string();
    }
    return asset.value("path", "");
}

}  // namespace

std::string projectScanFile(const std::string& project_path) {
    const nlohmann::json project = readProject(project_path);
    const auto& assets = project.value("assets", nlohmann::json::array());
    const int index = scanIndex(project);
    if (index < 0 || !assets.is_array() || index >= static_cast<int>(assets.size())) return {};
    return assetFile(assets[static_cast<std::size_t>(index)], std::filesystem::absolute(project_path).parent_path());
}

Content loadProjectContent(const std::string& project_path) {
    const nlohmann::json project = readProject(project_path);
    const auto& assets = project.value("assets", nlohmann::json::array());
    const int scan_index = scanIndex(project);
    const std::filesystem::path folder = std::filesystem::absolute(project_path).parent_path();
    Content content;
    Eigen::Matrix4d stage_from_world = Eigen::Matrix4d::Identity();
    std::vector<std::pair<int, ContentItem>> loaded;
    for (std::size_t i = 0; i < assets.size(); ++i) {
        const auto& a = assets[i];
        const std::string path = assetFile(a, folder);
        try {
            io::LoadOptions options;
            for (const auto& [name, v] : a.value("import_options", nlohmann::json::object()).items()) {
                if (v.is_boolean()) options.options.set(name, v.get<bool>());
                else if (v.is_number_integer()) options.options.set(name, v.get<std::int64_t>());
                else if (v.is_number()) options.options.set(name, v.get<double>());
                else if (v.is_string()) options.options.set(name, v.get<std::string>());
            }
            // As the studio read it: the file's own numbers, then its import transform, then its placement.
            io::LoadResult result = io::load(path, options);
            if (a.contains("import_transform")) applyTransform(result.data, transformFromJson(a["import_transform"]));
            const Transform placement = a.contains("placement") ? transformFromJson(a["placement"]) : Transform();
            ContentItem item{std::filesystem::path(path).filename().string(), path, std::make_shared<const AssetData>(std::move(result.data)),
                             placement.matrix()};
            if (static_cast<int>(i) == scan_index) stage_from_world = placement.inverse().matrix();
            loaded.emplace_back(static_cast<int>(i), std::move(item));
        } catch (const std::exception& e) {
            content.problems.push_back(std::string("left out: ") + e.what());
        }
    }
    if (project.contains("anchor") && project["anchor"].is_object() && project["anchor"].value("kind", "") == "spatial_anchor")
        content.anchor_uuid = project["anchor"].value("uuid", "");
    for (auto& [index, item] : loaded) {
        item.model_to_stage = stage_from_world * item.model_to_stage;  // STAGE is the scan's frame
        (index == scan_index ? content.scan : content.reconstructions).push_back(std::move(item));
    }
    return content;
}

}  // namespace mrc::xr
