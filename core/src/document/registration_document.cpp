#include "mrc/document/registration_document.h"

#include "mrc/registration/pipeline_parameters.h"
#include "mrc/util/error.h"
#include "mrc/util/hash.h"
#include "mrc/util/message_json.h"
#include "mrc/util/text_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace mrc::document {

using namespace registration;  // the result and parameters a document describes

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


}  // namespace

nlohmann::json importFacts(const io::ImportFrame& frame) {
    return {{"units", toString(frame.units)},
            {"up_axis", frame.up},
            {"up_reason", frame.up_reason.text()},
            {"up_reason_message", toJson(frame.up_reason)},
            {"transform", toJson(frame.transform)}};
}

nlohmann::json fileFacts(const std::string& path, const std::string& format, AssetKind kind, const io::ImportFrame& frame) {
    return {{"path", path}, {"content_hash", contentHashOfFile(path)}, {"format", format}, {"kind", toString(kind)}, {"import", importFacts(frame)}};
}

nlohmann::json fileFacts(const std::string& path, const io::LoadResult& loaded) {
    return fileFacts(path, loaded.format, kindOf(loaded.data), io::importFrameOf(loaded));
}

io::LoadOptions loadOptionsFromFacts(const std::string& path, const nlohmann::json& facts) {
    io::LoadOptions options;
    if (!facts.is_object() || !facts.contains("import") || !facts["import"].is_object()) return options;
    const auto& import = facts["import"];
    if (import.contains("up_axis") && import["up_axis"].is_string()) options.up = import["up_axis"].get<std::string>();
    if (import.contains("units") && import["units"].is_string()) {
        const auto importer = io::detectImporter(path);
        const auto specs = importer->parameters();
        if (std::any_of(specs.begin(), specs.end(), [](const auto& s) { return s.name == "units"; }))
            options.options.set("units", import["units"].get<std::string>());
    }
    return options;
}

void addFileFrameTransform(nlohmann::json& doc) {
    try {
        if (!doc.contains("source") || !doc.contains("target") || !doc["source"].contains("import") || !doc["target"].contains("import"))
            return;
        const Transform source_import = transformFromJson(doc["source"]["import"]["transform"]);
        const Transform target_import = transformFromJson(doc["target"]["import"]["transform"]);
        const Transform world = transformFromJson(doc.at("transform"));
        doc["file_frame_transform"] = toJson(target_import.inverse() * world * source_import);
    } catch (const nlohmann::json::exception& e) {
        throw ParameterError(std::string("registration result document: ") + e.what());
    }
}

void setAnchor(nlohmann::json& doc, const AnchorFrame& anchor) {
    if (!anchor.uuid.empty() && !isUuid(anchor.uuid))
        throw ParameterError("anchor UUID '" + anchor.uuid + "' is not of the form 8-4-4-4-12 hexadecimal digits");
    if (anchor.kind != "scan_frame" && anchor.kind != "spatial_anchor")
        throw ParameterError("anchor kind must be scan_frame or spatial_anchor, not '" + anchor.kind + "'");
    static const char* axes[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    if (std::find(std::begin(axes), std::end(axes), anchor.up_axis) == std::end(axes))
        throw ParameterError("anchor up axis must be one of +x, -x, +y, -y, +z, -z, not '" + anchor.up_axis + "'");
    nlohmann::json frame = {{"kind", anchor.kind}, {"name", anchor.name}, {"up_axis", anchor.up_axis}};
    if (!anchor.uuid.empty()) frame["uuid"] = anchor.uuid;
    doc["anchor"] = frame;
}

nlohmann::json anchoredDocument(const RegistrationResult& result, const PipelineParams& asked, const AnchorFrame& anchor,
                                const nlohmann::json& source_facts, const nlohmann::json& target_facts) {
    const PipelineParams& params = parametersUsed(result, asked);
    nlohmann::json doc = toJson(result, params);
    setAnchor(doc, anchor);
    doc["handedness"] = "right";
    doc["unity"] = unityTransformJson(result.transform);
    doc["methods"] = {{"coarse", toString(params.coarse)}, {"fine", params.fine_enabled ? toString(params.fine.method) : "none"}};
    nlohmann::json values = nlohmann::json::object();
    const plugin::ParameterValues all = pipelineParameterValues(params);
    for (const auto& [name, value] : all.all()) values[name] = toJson(value);
    doc["parameter_values"] = values;
    if (!source_facts.is_null()) doc["source"] = source_facts;
    if (!target_facts.is_null()) doc["target"] = target_facts;
    addFileFrameTransform(doc);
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
    return {{"schema", "mrcompare.unity-transform/1"},
            {"handedness", "left"},
            {"convention", "left-handed, +y up, +z forward (Unity): right-handed with z negated"},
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
    const std::string content = readTextFile(path);
    const auto first = content.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && content[first] == '{') {
        try {
            const auto json = nlohmann::json::parse(content);
            if (json.contains("transform")) return transformFromJson(json.at("transform"));  // a result document: right-handed
            // A bare transform says its handedness: Unity's (left, z negated) is mirrored back.
            const std::string handedness = json.value("handedness", std::string("right"));
            if (handedness == "left") return Transform::fromUnity(transformFromJson(json));
            if (handedness != "right")
                throw FileError(path, "handedness '" + handedness + "' is neither right nor left");
            if (json.contains("convention") && json.at("convention").is_string() &&
                json.at("convention").get<std::string>().rfind("left-handed", 0) == 0)
                return Transform::fromUnity(transformFromJson(json));  // written before `handedness` was
            return transformFromJson(json);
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
        return Transform::fromMatrix(m, Transform::kPrintedMatrixTolerance);
    } catch (const ParameterError& e) {
        throw FileError(path, e.what());
    }
}

RegistrationResult resultFromDocument(const nlohmann::json& doc) {
    try {
        if (doc.value("schema", std::string()) != "mrcompare.registration/1")
            throw ParameterError("schema is '" + doc.value("schema", std::string()) + "', not mrcompare.registration/1");
        RegistrationResult r;
        r.transform = transformFromJson(doc.at("transform"));
        r.coarse_transform = transformFromJson(doc.at("coarse_transform"));
        r.validity.valid = doc.at("verdict").at("valid").get<bool>();
        const auto& verdict = doc.at("verdict");
        r.validity.reasons = messagesOrTexts(verdict, "reasons", "reason_messages", "verdict");
        r.validity.doubtful = doc.at("verdict").value("status", std::string()) == "doubtful";
        const auto& m = doc.at("metrics");
        r.fitness = m.at("fitness").get<double>();
        r.inlier_rmse_m = m.at("inlier_rmse_m").get<double>();
        r.correspondences = m.value("correspondences", std::size_t(0));
        r.coarse_inliers = m.value("coarse_inliers", std::size_t(0));
        r.tls.max_clique = m.value("max_clique", std::size_t(0));
        r.tls.clique_exact = m.value("max_clique_exact", false);
        r.tau_used = m.value("tau_used", 0.0f);
        if (m.contains("constraint") && m.at("constraint").is_object()) {
            const auto& c = m.at("constraint");
            const auto vec = [](const nlohmann::json& v) { return Eigen::Vector3d(v.get<std::array<double, 3>>().data()); };
            r.constraint.judged = true;
            r.constraint.held_share = c.at("held_share").get<double>();
            r.constraint.weakest_direction = vec(c.at("weakest_direction"));
            r.constraint.kept_ratio = c.at("kept_ratio").get<double>();
            r.constraint.kept_direction = vec(c.at("kept_direction"));
            if (c.contains("best_shift_m")) r.constraint.best_shift_m = vec(c.at("best_shift_m"));
            r.constraint.shifted_share = c.value("shifted_share", 0.0);
            r.constraint.unshifted_share = c.value("unshifted_share", 0.0);
            if (c.contains("refined_shift_fitness") && c.at("refined_shift_fitness").is_number())
                r.constraint.refined_shift_fitness = c.at("refined_shift_fitness").get<double>();
            r.constraint.shift_taken = c.value("shift_taken", false);
            r.constraint.doubtful = r.validity.doubtful;
        }
        if (doc.contains("counts")) {
            const auto& c = doc.at("counts");
            r.source_points = c.value("source_points", std::size_t(0));
            r.source_after_filters = c.value("source_after_filters", std::size_t(0));
            r.source_outside_crop = c.value("source_outside_crop", std::size_t(0));
            r.target_points = c.value("target_points", std::size_t(0));
            r.target_after_filters = c.value("target_after_filters", std::size_t(0));
            r.source_keypoints = c.value("source_keypoints", std::size_t(0));
            r.target_keypoints = c.value("target_keypoints", std::size_t(0));
        }
        if (doc.contains("timings_s"))
            for (const auto& [stage, seconds] : doc.at("timings_s").items()) {
                if (stage == "total") r.total_seconds = seconds.get<double>();
                else r.timings.push_back({stage, seconds.get<double>()});
            }
        if (doc.contains("fine_timings_s")) {
            r.fine_preparation_seconds = doc.at("fine_timings_s").value("preparation", 0.0);
            r.fine_iteration_seconds = doc.at("fine_timings_s").value("iterations", 0.0);
        }
        if (doc.contains("fine_history"))
            for (const auto& h : doc.at("fine_history"))
                r.fine_history.push_back({h.at("cost").get<double>(), h.at("inliers").get<std::size_t>(), h.at("step").get<double>()});
        if (doc.contains("scale")) {
            const auto& s = doc.at("scale");
            r.scale.mode = s.at("mode").get<std::string>();
            r.scale.factor = s.at("factor").get<double>();
            r.scale.voxel_factor = s.value("voxel_factor", r.scale.factor);
            r.scale.voxel_m = s.at("voxel_m").get<double>();
            r.scale.explanation = messageOrText(s, "explanation", "explanation_message", "scale");
            r.scale.measured = s.contains("source");
            if (r.scale.measured) {
                r.scale.bound_by = s.value("bound_by", std::string());
                r.scale.noise_fitness_distance_m = s.value("noise_fitness_distance_m", 0.0);
                const auto cloud = [](const nlohmann::json& c) {
                    CloudScale out;
                    out.points = c.at("points").get<std::size_t>();
                    out.spacing_m = c.at("spacing_m").get<double>();
                    out.noise_m = c.value("noise_m", 0.0);
                    out.extents_m = Eigen::Vector3d(c.at("extents_m").get<std::array<double, 3>>().data());
                    return out;
                };
                r.scale.source = cloud(s.at("source"));
                r.scale.target = cloud(s.at("target"));
            }
        }
        if (doc.contains("attempts"))
            for (const auto& a : doc.at("attempts")) {
                r.attempts.push_back({messageOrText(a, "change", "change_message", "attempts"), a.at("status").get<std::string>(),
                                      a.at("fitness").get<double>(), a.at("voxel_m").get<double>(), a.at("seconds").get<double>(),
                                      messageOrText(a, "reason", "reason_message", "attempts")});
                if (a.value("chosen", false)) r.chosen_attempt = static_cast<int>(r.attempts.size()) - 1;
            }
        if (doc.contains("parameter_values")) r.parameters_used = paramsFromDocument(doc);
        return r;
    } catch (const nlohmann::json::exception& e) {
        throw ParameterError(std::string("registration result document: ") + e.what());
    }
}

PipelineParams paramsFromDocument(const nlohmann::json& doc) {
    PipelineParams p;
    // The document holds the values the run used, auto's scaling already in them: read back, they
    // run as they are (scaling them again would scale twice).
    p.scale.automatic = false;
    try {
        if (doc.contains("methods")) {
            p.coarse = coarseMethodFromString(doc.at("methods").at("coarse").get<std::string>());
            const std::string fine = doc.at("methods").at("fine").get<std::string>();
            p.fine_enabled = fine != "none";
            if (p.fine_enabled) p.fine.method = fineMethodFromString(fine);
        }
        if (doc.contains("parameter_values")) {
            const auto specs = pipelineParameterSpecs();
            plugin::ParameterValues values;
            for (const auto& spec : specs) {
                if (!doc.at("parameter_values").contains(spec.name)) continue;
                const auto& v = doc.at("parameter_values").at(spec.name);
                switch (spec.type) {
                    case plugin::ParameterType::Bool: values.set(spec.name, v.get<bool>()); break;
                    case plugin::ParameterType::Int: values.set(spec.name, v.get<std::int64_t>()); break;
                    case plugin::ParameterType::Double: values.set(spec.name, v.get<double>()); break;
                    default: values.set(spec.name, v.get<std::string>()); break;
                }
            }
            applyPipelineParameters(p, values);
        }
        const auto& filters = doc.contains("parameters") ? doc.at("parameters").value("source_filters", nlohmann::json::object()) : nlohmann::json::object();
        if (filters.contains("crop_centre_m")) {
            const auto c = filters.at("crop_centre_m").get<std::array<double, 3>>();
            p.source.crop_centre_m = Eigen::Vector3d(c[0], c[1], c[2]);
        }
        if (filters.contains("box_m") && !filters.at("box_m").is_null()) {
            const auto lo = filters.at("box_m").at("min").get<std::array<double, 3>>(), hi = filters.at("box_m").at("max").get<std::array<double, 3>>();
            p.source.box_m = Eigen::AlignedBox3d(Eigen::Vector3d(lo[0], lo[1], lo[2]), Eigen::Vector3d(hi[0], hi[1], hi[2]));
        }
    } catch (const nlohmann::json::exception& e) {
        throw ParameterError(std::string("registration parameters in the document: ") + e.what());
    }
    return p;
}

nlohmann::json readResultDocument(const std::string& path) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(readTextFile(path));
    } catch (const nlohmann::json::parse_error& e) {
        throw FileError(path, std::string("not valid JSON: ") + e.what(), FileLocation::atByte(e.byte));
    }
    if (!doc.is_object() || doc.value("schema", std::string()) != "mrcompare.registration/1" || !doc.contains("transform"))
        throw FileError(path, "not a registration result document (schema mrcompare.registration/1; mrcompare register --out writes one)");
    return doc;
}

AnchorFrame anchorFromText(const std::string& text, const std::string& up_axis) {
    AnchorFrame anchor;
    const auto colon = text.find(':');
    anchor.name = text.substr(0, colon);
    if (anchor.name.empty()) throw ParameterError("--anchor needs a name (NAME or NAME:UUID)");
    if (colon != std::string::npos) {
        anchor.kind = "spatial_anchor";
        anchor.uuid = text.substr(colon + 1);
    }
    anchor.up_axis = up_axis;
    return anchor;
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

}  // namespace mrc::document
