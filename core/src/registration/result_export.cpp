#include "mrc/registration/result_export.h"

#include "mrc/registration/pipeline_parameters.h"
#include "mrc/util/error.h"
#include "mrc/util/hash.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace mrc::registration {
namespace {

bool isUuid(const std::string& text) {
    if (text.size() != 36) return false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const bool dash = i == 8 || i == 13 || i == 18 || i == 23;
        if (dash ? text[i] != '-' : !std::isxdigit(static_cast<unsigned char>(text[i]))) return false;
    }
    return true;
}

nlohmann::json toJson(const plugin::ParameterValue& v) {
    return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileError(path, "cannot open");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

nlohmann::json fileFacts(const std::string& path, const io::LoadResult& loaded) {
    return {{"path", path}, {"content_hash", contentHashOfFile(path)}, {"format", loaded.format},
            {"kind", toString(kindOf(loaded.data))}};
}

nlohmann::json anchoredDocument(const RegistrationResult& result, const PipelineParams& params, const AnchorFrame& anchor,
                                const nlohmann::json& source_facts, const nlohmann::json& target_facts) {
    if (!anchor.uuid.empty() && !isUuid(anchor.uuid))
        throw ParameterError("anchor UUID '" + anchor.uuid + "' is not of the form 8-4-4-4-12 hexadecimal digits");
    if (anchor.kind != "scan_frame" && anchor.kind != "spatial_anchor")
        throw ParameterError("anchor kind must be scan_frame or spatial_anchor, not '" + anchor.kind + "'");
    nlohmann::json doc = toJson(result, params);
    nlohmann::json frame = {{"kind", anchor.kind}, {"name", anchor.name}, {"up_axis", anchor.up_axis}};
    if (!anchor.uuid.empty()) frame["uuid"] = anchor.uuid;
    doc["anchor"] = frame;
    doc["handedness"] = "right";
    doc["unity"] = unityTransformJson(result.transform);
    doc["methods"] = {{"coarse", toString(params.coarse)}, {"fine", params.fine_enabled ? toString(params.fine.method) : "none"}};
    nlohmann::json values = nlohmann::json::object();
    const plugin::ParameterValues all = pipelineParameterValues(params);
    for (const auto& [name, value] : all.all()) values[name] = toJson(value);
    doc["parameter_values"] = values;
    if (!source_facts.is_null()) doc["source"] = source_facts;
    if (!target_facts.is_null()) doc["target"] = target_facts;
    return doc;
}

nlohmann::json unityTransformJson(const Transform& transform) {
    Eigen::Matrix4d s = Eigen::Matrix4d::Identity();
    s(2, 2) = -1.0;
    const Eigen::Matrix4d m = s * transform.matrix() * s;
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
    // The mirrored rotation's quaternion: (w, x, y, z) -> (w, -x, -y, z); Unity orders it x, y, z, w.
    const auto q = transform.quaternionWxyz();
    const Eigen::Vector3d& t = transform.translation();
    return {{"convention", "left-handed, +y up, +z forward (Unity): right-handed with z negated"},
            {"matrix_row_major", rows},
            {"quaternion_xyzw", {-q[1], -q[2], q[3], q[0]}},
            {"position_m", {t.x(), t.y(), -t.z()}},
            {"scale", transform.scale()}};
}

std::string matrixText(const Transform& transform, const std::string& comment) {
    std::ostringstream out;
    if (!comment.empty()) out << "# " << comment << "\n";
    out << std::setprecision(17);
    const Eigen::Matrix4d m = transform.matrix();
    for (int r = 0; r < 4; ++r) out << m(r, 0) << " " << m(r, 1) << " " << m(r, 2) << " " << m(r, 3) << "\n";
    return out.str();
}

Transform readTransformFile(const std::string& path) {
    const std::string content = readText(path);
    const auto first = content.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && content[first] == '{') {
        try {
            const auto json = nlohmann::json::parse(content);
            return transformFromJson(json.contains("transform") ? json.at("transform") : json);
        } catch (const nlohmann::json::exception& e) {
            throw FileError(path, std::string("not a transform JSON: ") + e.what());
        } catch (const ParameterError& e) {
            throw FileError(path, std::string("not a transform: ") + e.what());
        }
    }
    Eigen::Matrix4d m;
    std::istringstream lines(content);
    std::string line;
    int row = 0;
    std::uint64_t line_number = 0;
    while (std::getline(lines, line) && row < 4) {
        ++line_number;
        const auto start = line.find_first_not_of(" \t\r");
        if (start == std::string::npos || line[start] == '#') continue;
        std::istringstream values(line);
        for (int c = 0; c < 4; ++c)
            if (!(values >> m(row, c))) throw FileError(path, "a 4x4 matrix needs 4 numbers per row", FileLocation::atLine(line_number));
        ++row;
    }
    if (row != 4) throw FileError(path, "a 4x4 matrix needs 4 rows");
    try {
        return Transform::fromMatrix(m);
    } catch (const ParameterError& e) {
        throw FileError(path, e.what());
    }
}

AnchorFrame anchorFromDocument(const nlohmann::json& document) {
    AnchorFrame anchor;
    if (!document.contains("anchor")) return anchor;
    const auto& a = document.at("anchor");
    anchor.kind = a.value("kind", anchor.kind);
    anchor.name = a.value("name", anchor.name);
    anchor.uuid = a.value("uuid", std::string());
    anchor.up_axis = a.value("up_axis", anchor.up_axis);
    return anchor;
}

}  // namespace mrc::registration
