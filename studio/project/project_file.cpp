#include "project/project_file.h"

#include "mrc/document/registration_document.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"
#include "mrc/util/text_file.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>

#include <nlohmann/json.hpp>


namespace mrc::studio {
namespace {

constexpr const char* kSchema = "mrcompare.project/1";

nlohmann::json toJson(const plugin::ParameterValues& values) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, value] : values.all()) out[name] = std::visit([](const auto& v) { return nlohmann::json(v); }, value);
    return out;
}

plugin::ParameterValues valuesFromJson(const nlohmann::json& j) {
    plugin::ParameterValues out;
    for (const auto& [name, v] : j.items()) {
        if (v.is_boolean()) out.set(name, v.get<bool>());
        else if (v.is_number_integer()) out.set(name, v.get<std::int64_t>());
        else if (v.is_number()) out.set(name, v.get<double>());
        else out.set(name, v.get<std::string>());
    }
    return out;
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d vec(const nlohmann::json& j) {
    const auto a = j.get<std::array<double, 3>>();
    return {a[0], a[1], a[2]};
}

nlohmann::json toJson(const FilterSettings& f) {
    return {{"crop", f.base.crop},
            {"crop_radius_m", f.base.crop_radius_m},
            {"crop_centre_m", vec(f.base.crop_centre_m)},
            {"box", f.base.box},
            {"box_min_m", vec(f.base.box_m.min())},
            {"box_max_m", vec(f.base.box_m.max())},
            {"density", f.base.density},
            {"density_cell_m", f.base.density_cell_m},
            {"density_min_points", f.base.density_min_points},
            {"min_opacity", f.base.min_opacity},
            {"tau", f.tau ? nlohmann::json(*f.tau) : nlohmann::json("auto")},
            {"removed_effect", f.removed_effect},
            {"colour_by_rho", f.colour_by_rho},
            {"preview", f.preview}};
}

FilterSettings filtersFromJson(const nlohmann::json& j) {
    FilterSettings f;
    f.base.crop = j.at("crop").get<bool>();
    f.base.crop_radius_m = j.at("crop_radius_m").get<double>();
    f.base.crop_centre_m = vec(j.at("crop_centre_m"));
    f.base.box = j.at("box").get<bool>();
    f.base.box_m = Eigen::AlignedBox3d(vec(j.at("box_min_m")), vec(j.at("box_max_m")));
    f.base.density = j.at("density").get<bool>();
    f.base.density_cell_m = j.at("density_cell_m").get<double>();
    f.base.density_min_points = j.at("density_min_points").get<int>();
    f.base.min_opacity = j.at("min_opacity").get<double>();
    if (j.at("tau").is_number()) f.tau = j.at("tau").get<double>();
    f.removed_effect = j.value("removed_effect", 1);
    f.colour_by_rho = j.value("colour_by_rho", false);
    f.preview = j.value("preview", true);  // projects from before the switch showed their filters
    return f;
}

nlohmann::json runJson(const RegistrationRun& run) {
    document::AnchorFrame none;
    nlohmann::json doc = document::anchoredDocument(run.result, run.params, none, nullptr, nullptr);
    return {{"id", run.id},
            {"source", run.source_index},
            {"target", run.target_index},
            {"initial", mrc::toJson(run.initial)},
            {"placement_before", mrc::toJson(run.placement_before)},
            {"document", doc},
            {"residuals",
             {{"within_1cm", run.residuals.within_1cm},
              {"within_2cm", run.residuals.within_2cm},
              {"within_5cm", run.residuals.within_5cm},
              {"median_m", run.residuals.median_m},
              {"mean_m", run.residuals.mean_m}}}};
}

std::shared_ptr<RegistrationRun> runFromJson(const nlohmann::json& j, const std::vector<ProjectState::Asset>& assets) {
    auto run = std::make_shared<RegistrationRun>();
    run->id = j.at("id").get<int>();
    run->source_index = j.at("source").get<int>();
    run->target_index = j.at("target").get<int>();
    if (run->source_index < 0 || run->target_index < 0 || run->source_index >= static_cast<int>(assets.size()) ||
        run->target_index >= static_cast<int>(assets.size()))
        throw ParameterError("registration " + std::to_string(run->id) + " refers to an asset the project does not have");
    run->source_path = assets[static_cast<std::size_t>(run->source_index)].path;
    run->target_path = assets[static_cast<std::size_t>(run->target_index)].path;
    run->initial = transformFromJson(j.at("initial"));
    run->placement_before = transformFromJson(j.at("placement_before"));
    run->result = document::resultFromDocument(j.at("document"));
    run->params = document::paramsFromDocument(j.at("document"));
    const auto& r = j.at("residuals");
    run->residuals.within_1cm = r.value("within_1cm", 0.0);
    run->residuals.within_2cm = r.value("within_2cm", 0.0);
    run->residuals.within_5cm = r.value("within_5cm", 0.0);
    run->residuals.median_m = r.value("median_m", 0.0);
    run->residuals.mean_m = r.value("mean_m", 0.0);
    return run;
}

}  // namespace

void writeProject(const QString& path, const ProjectState& state) {
    const QDir folder = QFileInfo(path).absoluteDir();
    nlohmann::json assets = nlohmann::json::array();
    for (const auto& a : state.assets) {
        const QString relative = folder.relativeFilePath(a.path);
        const auto& c = a.appearance.colour;
        assets.push_back({{"path", QFileInfo(a.path).absoluteFilePath().toStdString()},
                          {"relative_path", relative.startsWith("..") ? nlohmann::json(nullptr) : nlohmann::json(relative.toStdString())},
                          {"import_options", toJson(a.import_options)},
                          {"appearance",
                           {{"single_colour", a.appearance.single_colour},
                            {"colour", {c[0], c[1], c[2]}},
                            {"point_size_px", a.appearance.point_size_px},
                            {"opacity", a.appearance.opacity}}},
                          {"placement", mrc::toJson(a.placement)},
                          {"import_transform", mrc::toJson(a.import_transform)},
                          {"filters", a.filters ? toJson(*a.filters) : nlohmann::json(nullptr)},
                          {"visible", a.visible}});
    }
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& run : state.runs) runs.push_back(runJson(*run));
    nlohmann::json doc = {{"schema", kSchema},
                          {"saved_at", QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString()},
                          {"assets", assets},
                          {"runs", runs},
                          {"side_by_side", state.side_by_side},
                          {"selected_run", state.selected_run},
                          {"point_pairs", [&] {
                               nlohmann::json pairs = nlohmann::json::array();
                               const auto point = [](const std::optional<Eigen::Vector3d>& p) {
                                   return p ? nlohmann::json{p->x(), p->y(), p->z()} : nlohmann::json(nullptr);
                               };
                               for (const auto& [s, t] : state.point_pairs) pairs.push_back({{"source_m", point(s)}, {"target_m", point(t)}});
                               return pairs;
                           }()},
                          {"anchor",
                           {{"kind", state.anchor.kind.toStdString()},
                            {"name", state.anchor.name.toStdString()},
                            {"uuid", state.anchor.uuid.toStdString()},
                            {"up_axis", state.anchor.up_axis.toStdString()}}}};
    if (state.camera)
        doc["camera"] = {{"position", state.camera->position},
                         {"focal_point", state.camera->focal_point},
                         {"view_up", state.camera->view_up},
                         {"view_angle_deg", state.camera->view_angle_deg}};
    writeFileAtomically(path.toStdString(), [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
}

ProjectState readProject(const QString& path) {
    const std::string file = path.toStdString();
    const std::string text = readTextFile(file);
    ProjectState state;
    try {
        const nlohmann::json doc = nlohmann::json::parse(text);
        if (!doc.is_object() || doc.value("schema", std::string()) != kSchema)
            throw FileError(file, "not an MR-Compare project (schema " + std::string(kSchema) + ")");
        const QDir folder = QFileInfo(path).absoluteDir();
        for (const auto& a : doc.at("assets")) {
            ProjectState::Asset asset;
            asset.path = QString::fromStdString(a.at("path").get<std::string>());
            // A moved project: the relative path, if it leads to the file, wins.
            if (a.contains("relative_path") && a.at("relative_path").is_string()) {
                const QString relative = folder.absoluteFilePath(QString::fromStdString(a.at("relative_path").get<std::string>()));
                if (QFileInfo::exists(relative)) asset.path = relative;
            }
            asset.import_options = valuesFromJson(a.value("import_options", nlohmann::json::object()));
            const auto& look = a.at("appearance");
            asset.appearance.single_colour = look.at("single_colour").get<bool>();
            asset.appearance.colour = look.at("colour").get<std::array<float, 3>>();
            asset.appearance.point_size_px = look.at("point_size_px").get<float>();
            asset.appearance.opacity = look.at("opacity").get<float>();
            asset.placement = transformFromJson(a.at("placement"));
            if (a.contains("import_transform")) asset.import_transform = transformFromJson(a.at("import_transform"));
            if (a.contains("filters") && !a.at("filters").is_null()) asset.filters = filtersFromJson(a.at("filters"));
            asset.visible = a.value("visible", true);
            state.assets.push_back(std::move(asset));
        }
        for (const auto& r : doc.at("runs")) state.runs.push_back(runFromJson(r, state.assets));
        state.side_by_side = doc.value("side_by_side", false);
        state.selected_run = doc.value("selected_run", -1);
        for (const auto& pair : doc.value("point_pairs", nlohmann::json::array())) {
            const auto point = [](const nlohmann::json& j) -> std::optional<Eigen::Vector3d> {
                if (j.is_null()) return std::nullopt;
                const auto v = j.get<std::array<double, 3>>();
                return Eigen::Vector3d(v[0], v[1], v[2]);
            };
            state.point_pairs.emplace_back(point(pair.at("source_m")), point(pair.at("target_m")));
        }
        if (doc.contains("anchor")) {
            const auto& a = doc.at("anchor");
            state.anchor = {QString::fromStdString(a.value("kind", std::string("scan_frame"))), QString::fromStdString(a.value("name", std::string("scan"))),
                            QString::fromStdString(a.value("uuid", std::string())), QString::fromStdString(a.value("up_axis", std::string("+y")))};
        }
        if (doc.contains("camera")) {
            ProjectState::Camera camera;
            const auto& c = doc.at("camera");
            camera.position = c.at("position").get<std::array<double, 3>>();
            camera.focal_point = c.at("focal_point").get<std::array<double, 3>>();
            camera.view_up = c.at("view_up").get<std::array<double, 3>>();
            camera.view_angle_deg = c.value("view_angle_deg", 30.0);
            state.camera = camera;
        }
    } catch (const nlohmann::json::exception& e) {
        throw FileError(file, std::string("malformed project: ") + e.what());
    } catch (const FileError&) {
        throw;
    } catch (const Error& e) {
        throw FileError(file, e.what());
    }
    return state;
}

}  // namespace mrc::studio
