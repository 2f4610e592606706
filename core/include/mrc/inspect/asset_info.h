// The facts `mrcompare info` and the studio's properties panel show about a loaded file.
#pragma once

#include "mrc/io/load.h"

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace mrc::inspect {

struct Bounds {
    Eigen::Vector3d min = Eigen::Vector3d::Zero();
    Eigen::Vector3d max = Eigen::Vector3d::Zero();
    bool valid = false;  // false for an empty asset
};
Bounds boundsOf(const FloatArray& xyz);

// Histogram of log10 ρ on a fixed grid from 1e-7 to 1 (the τ slider's range), half a decade a bin;
// values below 1e-7 count in the first bin.
struct AnisotropyStats {
    double min = 0, median = 0, max = 0;
    double histogram_log10_low = -7.0, histogram_log10_high = 0.0;
    std::vector<std::size_t> histogram;
};
// Over all splats (ρ = min σ / max σ); nullopt for an empty cloud.
std::optional<AnisotropyStats> anisotropyStats(const GaussianCloud& cloud);

struct AssetInfo {
    std::string path;
    std::string format;
    AssetKind kind = AssetKind::PointCloud;
    std::size_t file_bytes = 0;
    std::size_t memory_bytes = 0;
    std::size_t count = 0;  // points, splats or vertices
    std::size_t faces = 0;
    Bounds bounds;
    bool has_normals = false, has_colors = false;
    std::vector<std::string> scalar_fields;
    // Gaussian clouds
    std::optional<int> sh_degree;
    std::optional<AnisotropyStats> anisotropy;
    bool surfels = false, antialiased = false;
    std::string convention;
    std::optional<double> mean_opacity;
    LengthUnit units = LengthUnit::Metres;
    std::string up_axis;         // as the file or format states it
    std::string world_up;        // the file's axis taken as up by loadIntoWorld; "" for a raw load
    Message world_up_reason;
    std::size_t textures = 0;    // meshes: embedded or referenced images read
    std::vector<Message> warnings;
};

// Bounds are of the data as loaded: in the world frame (metres, +y up) after io::loadIntoWorld.
AssetInfo describe(const std::string& path, const io::LoadResult& loaded);
nlohmann::json toJson(const AssetInfo& info);
std::string toText(const AssetInfo& info);

}  // namespace mrc::inspect
