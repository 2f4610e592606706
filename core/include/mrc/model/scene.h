// A scene: the named assets a user compares (reconstructions and scans), each remembered by file,
// content hash, kind, units and the transform that places it.
#pragma once

#include "mrc/model/gaussian_cloud.h"
#include "mrc/model/point_cloud.h"
#include "mrc/model/transform.h"
#include "mrc/model/triangle_mesh.h"

#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mrc {

enum class AssetKind { PointCloud, GaussianCloud, Mesh };
const char* toString(AssetKind kind);
AssetKind assetKindFromString(const std::string& name);  // throws ParameterError

enum class LengthUnit { Metres, Centimetres, Millimetres, Inches, Feet };
const char* toString(LengthUnit unit);
LengthUnit lengthUnitFromString(const std::string& name);  // throws ParameterError
double metresPerUnit(LengthUnit unit);

// The decoded content of an asset.
using AssetData = std::variant<PointCloud, GaussianCloud, TriangleMesh>;
AssetKind kindOf(const AssetData& data);
// Where an asset's elements are: splat centres, mesh vertices or points (x, y, z each).
const FloatArray& positionsOf(const AssetData& data);
// The box of those positions (x, y, z each) after `placement`, point by point (exact for rotations).
Eigen::AlignedBox3d placedBounds(const FloatArray& xyz, const Eigen::Matrix4d& placement = Eigen::Matrix4d::Identity());
// The asset as a point cloud of those positions (a registration target that is no scan).
PointCloud asPointCloud(const AssetData& data);

struct Asset {
    std::string name;           // unique within the scene
    std::string path;           // file it was loaded from
    std::string content_hash;   // contentHash() of that file when it was loaded
    AssetKind kind = AssetKind::PointCloud;
    LengthUnit units = LengthUnit::Metres;
    Transform import_transform;  // places the file's coordinates (after unit scaling) in the scene
    std::shared_ptr<const AssetData> data;  // may be empty (e.g. a scene read back from a project)
};

class Scene {
public:
    // Adds an asset; throws ParameterError when the name is empty or taken.
    Asset& add(Asset asset);
    const Asset* find(const std::string& name) const;
    Asset* find(const std::string& name);
    bool remove(const std::string& name);
    const std::vector<Asset>& assets() const { return assets_; }
    std::size_t size() const { return assets_.size(); }
    // A name not yet taken, from a base such as a file stem ("room", "room 2", ...).
    std::string uniqueName(const std::string& base) const;

private:
    std::vector<Asset> assets_;
};

// JSON form of a scene's descriptors (not the data arrays): used by projects and results.
nlohmann::json toJson(const Transform& transform);
Transform transformFromJson(const nlohmann::json& json);  // throws ParameterError
nlohmann::json toJson(const Scene& scene);
Scene sceneFromJson(const nlohmann::json& json);  // throws ParameterError

}  // namespace mrc
