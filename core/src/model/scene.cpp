#include "mrc/model/scene.h"

#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace mrc {

const char* toString(AssetKind kind) {
    switch (kind) {
        case AssetKind::PointCloud: return "point_cloud";
        case AssetKind::GaussianCloud: return "gaussian_cloud";
        case AssetKind::Mesh: return "mesh";
    }
    return "unknown";
}

AssetKind assetKindFromString(const std::string& name) {
    for (AssetKind kind : {AssetKind::PointCloud, AssetKind::GaussianCloud, AssetKind::Mesh})
        if (name == toString(kind)) return kind;
    throw ParameterError("unknown asset kind '" + name + "'");
}

const char* toString(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::Metres: return "m";
        case LengthUnit::Centimetres: return "cm";
        case LengthUnit::Millimetres: return "mm";
        case LengthUnit::Inches: return "in";
        case LengthUnit::Feet: return "ft";
    }
    return "m";
}

LengthUnit lengthUnitFromString(const std::string& name) {
    for (LengthUnit unit : {LengthUnit::Metres, LengthUnit::Centimetres, LengthUnit::Millimetres, LengthUnit::Inches,
                            LengthUnit::Feet})
        if (name == toString(unit)) return unit;
    throw ParameterError("unknown length unit '" + name + "' (expected m, cm, mm, in or ft)");
}

double metresPerUnit(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::Metres: return 1.0;
        case LengthUnit::Centimetres: return 0.01;
        case LengthUnit::Millimetres: return 0.001;
        case LengthUnit::Inches: return 0.0254;
        case LengthUnit::Feet: return 0.3048;
    }
    return 1.0;
}

AssetKind kindOf(const AssetData& data) {
    if (std::holds_alternative<PointCloud>(data)) return AssetKind::PointCloud;
    if (std::holds_alternative<GaussianCloud>(data)) return AssetKind::GaussianCloud;
    return AssetKind::Mesh;
}

Asset& Scene::add(Asset asset) {
    if (asset.name.empty()) throw ParameterError("an asset needs a name");
    if (find(asset.name)) throw ParameterError("the scene already has an asset named '" + asset.name + "'");
    if (asset.data && kindOf(*asset.data) != asset.kind)
        throw ParameterError("asset '" + asset.name + "': its kind does not match its data");
    assets_.push_back(std::move(asset));
    return assets_.back();
}

const Asset* Scene::find(const std::string& name) const {
    auto it = std::find_if(assets_.begin(), assets_.end(), [&](const Asset& a) { return a.name == name; });
    return it == assets_.end() ? nullptr : &*it;
}

Asset* Scene::find(const std::string& name) {
    return const_cast<Asset*>(static_cast<const Scene*>(this)->find(name));
}

bool Scene::remove(const std::string& name) {
    auto it = std::find_if(assets_.begin(), assets_.end(), [&](const Asset& a) { return a.name == name; });
    if (it == assets_.end()) return false;
    assets_.erase(it);
    return true;
}

std::string Scene::uniqueName(const std::string& base) const {
    const std::string stem = base.empty() ? "asset" : base;
    if (!find(stem)) return stem;
    for (int i = 2;; ++i) {
        std::string candidate = stem + " " + std::to_string(i);
        if (!find(candidate)) return candidate;
    }
}

const FloatArray& positionsOf(const AssetData& data) {
    if (const auto* splats = std::get_if<GaussianCloud>(&data)) return splats->means;
    if (const auto* mesh = std::get_if<TriangleMesh>(&data)) return mesh->vertices;
    return std::get<PointCloud>(data).positions;
}

Eigen::AlignedBox3d placedBounds(const FloatArray& xyz, const Eigen::Matrix4d& placement) {
    Eigen::AlignedBox3d box;
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) box.extend((placement * Eigen::Vector4d(xyz[i], xyz[i + 1], xyz[i + 2], 1.0)).head<3>());
    return box;
}

PointCloud asPointCloud(const AssetData& data) {
    if (const auto* points = std::get_if<PointCloud>(&data)) return *points;
    PointCloud cloud;
    cloud.positions = positionsOf(data);
    return cloud;
}

nlohmann::json toJson(const Transform& transform) {
    const Eigen::Matrix4d m = transform.matrix();
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
    const auto q = transform.quaternionWxyz();
    const Eigen::Vector3d& t = transform.translation();
    return {{"matrix_row_major", rows},
            {"quaternion_wxyz", {q[0], q[1], q[2], q[3]}},
            {"translation_m", {t.x(), t.y(), t.z()}},
            {"scale", transform.scale()}};
}

Transform transformFromJson(const nlohmann::json& json) {
    try {
        if (json.contains("matrix_row_major")) {
            const auto& rows = json.at("matrix_row_major");
            if (!rows.is_array() || rows.size() != 4) throw ParameterError("matrix_row_major must have 4 rows");
            Eigen::Matrix4d m;
            for (int r = 0; r < 4; ++r) {
                if (!rows[r].is_array() || rows[r].size() != 4) throw ParameterError("each matrix row must have 4 numbers");
                for (int c = 0; c < 4; ++c) m(r, c) = rows[r][c].get<double>();
            }
            return Transform::fromMatrix(m, Transform::kPrintedMatrixTolerance);
        }
        const auto q = json.at("quaternion_wxyz").get<std::array<double, 4>>();
        const auto t = json.at("translation_m").get<std::array<double, 3>>();
        return Transform::fromWxyz(q, Eigen::Vector3d(t[0], t[1], t[2]), json.value("scale", 1.0));
    } catch (const nlohmann::json::exception& e) {
        throw ParameterError(std::string("malformed transform: ") + e.what());
    }
}

nlohmann::json toJson(const Scene& scene) {
    nlohmann::json assets = nlohmann::json::array();
    for (const Asset& asset : scene.assets())
        assets.push_back({{"name", asset.name},
                          {"path", asset.path},
                          {"content_hash", asset.content_hash},
                          {"kind", toString(asset.kind)},
                          {"units", toString(asset.units)},
                          {"import_transform", toJson(asset.import_transform)}});
    return {{"assets", assets}};
}

Scene sceneFromJson(const nlohmann::json& json) {
    Scene scene;
    try {
        for (const auto& entry : json.at("assets")) {
            Asset asset;
            asset.name = entry.at("name").get<std::string>();
            asset.path = entry.at("path").get<std::string>();
            asset.content_hash = entry.value("content_hash", "");
            asset.kind = assetKindFromString(entry.at("kind").get<std::string>());
            asset.units = lengthUnitFromString(entry.value("units", "m"));
            if (entry.contains("import_transform")) asset.import_transform = transformFromJson(entry.at("import_transform"));
            scene.add(std::move(asset));
        }
    } catch (const nlohmann::json::exception& e) {
        throw ParameterError(std::string("malformed scene: ") + e.what());
    }
    return scene;
}

}  // namespace mrc
