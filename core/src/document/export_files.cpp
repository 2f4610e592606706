#include "mrc/document/export_files.h"

#include "mrc/io/load.h"
#include "mrc/model/apply_transform.h"
#include "mrc/util/atomic_file.h"

#include <filesystem>

namespace mrc::document {

registration::ResidualParams exportResidualParams() {
    registration::ResidualParams params;
    params.mode = registration::ResidualMode::NearestPoint;
    params.max_distance_m = 0.5f;
    return params;
}

nlohmann::json residualSummary(const registration::Residuals& r) {
    return {{"mode", "nearest_point"}, {"within_1cm", r.within_1cm}, {"within_2cm", r.within_2cm}, {"within_5cm", r.within_5cm},
            {"median_m", r.median_m},  {"mean_m", r.mean_m},         {"points", r.distance_m.size()}};
}

std::vector<std::string> writeExport(const nlohmann::json& document, const std::string& json_path, const ExportChoice& choice) {
    namespace fs = std::filesystem;
    const fs::path path = fs::absolute(json_path);
    std::string stem = path.filename().string();
    if (stem.size() > 5 && stem.substr(stem.size() - 5) == ".json") stem.resize(stem.size() - 5);
    if (stem.size() > 13 && stem.substr(stem.size() - 13) == ".registration") stem.resize(stem.size() - 13);
    const std::string base = (path.parent_path() / stem).string();
    std::vector<std::string> written;
    writeFileAtomically(json_path, [&](std::ostream& out) { out << document.dump(2) << "\n"; });
    written.push_back(json_path);
    if (choice.unity) {
        writeFileAtomically(base + ".unity.json", [&](std::ostream& out) { out << document.at("unity").dump(2) << "\n"; });
        written.push_back(base + ".unity.json");
    }
    const Transform transform = transformFromJson(document.at("transform"));
    if (choice.matrix) {
        auto name = [&](const char* role) {
            return document.contains(role) && document[role].is_object() ? fs::path(document[role].value("path", std::string(role))).filename().string()
                                                                           : std::string(role);
        };
        writeFileAtomically(base + ".matrix.txt", [&](std::ostream& out) {
            out << matrixText(transform, "maps " + name("source") + " into the frame of " + name("target") + " (metres, row-major)");
        });
        written.push_back(base + ".matrix.txt");
    }
    if (choice.aligned_source) {
        AssetData moved = *choice.aligned_source;
        applyTransform(moved, transform);
        io::save(base + ".aligned.ply", moved);  // the PLY writers write through a temporary file too
        written.push_back(base + ".aligned.ply");
    }
    return written;
}

}  // namespace mrc::document
