#include "mrc/inspect/asset_info.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace mrc::inspect {

Bounds boundsOf(const FloatArray& xyz) {
    Bounds bounds;
    if (xyz.size() < 3) return bounds;
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f hi = -lo;
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
        const Eigen::Vector3f p(xyz[i], xyz[i + 1], xyz[i + 2]);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    bounds.min = lo.cast<double>();
    bounds.max = hi.cast<double>();
    bounds.valid = true;
    return bounds;
}

std::optional<AnisotropyStats> anisotropyStats(const GaussianCloud& cloud) {
    const std::size_t n = cloud.size();
    if (n == 0) return std::nullopt;
    std::vector<float> rho(n);
    for (std::size_t i = 0; i < n; ++i) rho[i] = cloud.anisotropy(i);
    AnisotropyStats stats;
    const auto [lo, hi] = std::minmax_element(rho.begin(), rho.end());
    stats.min = *lo;
    stats.max = *hi;
    constexpr int kBinsPerDecade = 2;
    const int bins = static_cast<int>((stats.histogram_log10_high - stats.histogram_log10_low) * kBinsPerDecade);
    stats.histogram.assign(static_cast<std::size_t>(bins), 0);
    for (float r : rho) {
        const double position = (std::log10(std::max(r, 1e-30f)) - stats.histogram_log10_low) * kBinsPerDecade;
        const int bin = std::clamp(static_cast<int>(std::floor(position)), 0, bins - 1);
        ++stats.histogram[static_cast<std::size_t>(bin)];
    }
    auto middle = rho.begin() + static_cast<std::ptrdiff_t>(n / 2);
    std::nth_element(rho.begin(), middle, rho.end());
    stats.median = *middle;
    if (n % 2 == 0) stats.median = 0.5 * (stats.median + *std::max_element(rho.begin(), middle));
    return stats;
}

AssetInfo describe(const std::string& path, const io::LoadResult& loaded) {
    AssetInfo info;
    info.path = path;
    info.format = loaded.format;
    info.kind = kindOf(loaded.data);
    std::error_code ec;
    info.file_bytes = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
    info.warnings = loaded.report.warnings;
    info.units = loaded.units;
    info.up_axis = loaded.up_axis;
    info.world_up = loaded.world_up;
    info.world_up_reason = loaded.world_up_reason;
    if (const auto* cloud = std::get_if<PointCloud>(&loaded.data)) {
        info.count = cloud->size();
        info.bounds = boundsOf(cloud->positions);
        info.has_normals = cloud->hasNormals();
        info.has_colors = cloud->hasColors();
        for (const auto& field : cloud->scalar_fields) info.scalar_fields.push_back(field.name);
        info.memory_bytes = cloud->memoryBytes();
    } else if (const auto* splats = std::get_if<GaussianCloud>(&loaded.data)) {
        info.count = splats->size();
        info.bounds = boundsOf(splats->means);
        info.sh_degree = splats->sh_degree;
        info.anisotropy = anisotropyStats(*splats);
        info.surfels = splats->surfels;
        info.antialiased = splats->antialiased;
        info.has_colors = true;
        info.convention = toString(splats->convention);
        if (!splats->empty()) {
            double sum = 0.0;
            for (std::size_t i = 0; i < splats->size(); ++i) sum += splats->alpha(i);
            info.mean_opacity = sum / static_cast<double>(splats->size());
        }
        info.memory_bytes = splats->memoryBytes();
    } else if (const auto* mesh = std::get_if<TriangleMesh>(&loaded.data)) {
        info.count = mesh->vertexCount();
        info.faces = mesh->faceCount();
        info.bounds = boundsOf(mesh->vertices);
        info.has_normals = !mesh->normals.empty();
        info.has_colors = !mesh->colors.empty() || !mesh->textures.empty();
        info.textures = mesh->textures.size();
        info.memory_bytes = mesh->memoryBytes();
    }
    return info;
}

namespace {
nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
}

nlohmann::json toJson(const AssetInfo& info) {
    nlohmann::json j = {{"path", info.path},
                        {"format", info.format},
                        {"kind", toString(info.kind)},
                        {"file_bytes", info.file_bytes},
                        {"memory_bytes", info.memory_bytes},
                        {"count", info.count},
                        {"has_normals", info.has_normals},
                        {"has_colors", info.has_colors},
                        {"units", toString(info.units)},
                        {"up_axis", info.up_axis},
                        {"world_up", info.world_up},
                        {"world_up_reason", info.world_up_reason.text()},
                        {"warnings", englishTexts(info.warnings)}};
    if (info.kind == AssetKind::Mesh) j["faces"] = info.faces, j["textures"] = info.textures;
    if (!info.scalar_fields.empty()) j["scalar_fields"] = info.scalar_fields;
    if (info.bounds.valid) {
        j["bounds"] = {{"min", vec(info.bounds.min)}, {"max", vec(info.bounds.max)},
                       {"size", vec(info.bounds.max - info.bounds.min)}};
    }
    if (info.sh_degree) {
        j["sh_degree"] = *info.sh_degree;
        j["surfels"] = info.surfels;
        j["antialiased"] = info.antialiased;
        j["convention"] = info.convention;
    }
    if (info.mean_opacity) j["mean_opacity"] = *info.mean_opacity;
    if (info.anisotropy) {
        const auto& a = *info.anisotropy;
        j["anisotropy"] = {{"min", a.min},
                           {"median", a.median},
                           {"max", a.max},
                           {"histogram_log10_range", {a.histogram_log10_low, a.histogram_log10_high}},
                           {"histogram", a.histogram}};
    }
    return j;
}

std::string toText(const AssetInfo& info) {
    std::ostringstream out;
    out << info.path << "\n";
    const char* kind_words = info.kind == AssetKind::GaussianCloud ? "3D Gaussian splats" : info.kind == AssetKind::Mesh ? "triangle mesh" : "point cloud";
    out << "  format        " << kind_words << ", read by the '" << info.format << "' importer\n";
    out << "  file size     " << info.file_bytes << " bytes; in memory " << info.memory_bytes << " bytes\n";
    const char* noun = info.kind == AssetKind::GaussianCloud ? "splats" : info.kind == AssetKind::Mesh ? "vertices" : "points";
    out << "  " << std::left << std::setw(14) << noun << info.count << "\n";
    if (info.kind == AssetKind::Mesh) out << "  faces         " << info.faces << "; " << info.textures << " texture(s)\n";
    out << "  units         " << toString(info.units) << (info.units != LengthUnit::Metres && !info.world_up.empty() ? ", scaled to metres" : "")
        << (info.up_axis.empty() ? "" : "; the file's up axis " + info.up_axis) << "\n";
    if (!info.world_up.empty())
        out << "  up            " << (info.world_up == "+y" ? std::string("+y, as in the file") : "the file's " + info.world_up + ", turned to the world's +y")
            << " (" << info.world_up_reason << ")\n";
    out << std::setprecision(4) << std::fixed;
    if (info.bounds.valid) {
        const Eigen::Vector3d size = info.bounds.max - info.bounds.min;
        out << (info.world_up.empty() ? "  bounds        [" : "  bounds (m)    [")<< info.bounds.min.x() << ", " << info.bounds.min.y() << ", " << info.bounds.min.z()
            << "] .. [" << info.bounds.max.x() << ", " << info.bounds.max.y() << ", " << info.bounds.max.z() << "]\n";
        out << "  size          " << size.x() << " x " << size.y() << " x " << size.z() << "\n";
    }
    if (info.kind == AssetKind::PointCloud) {
        out << "  normals       " << (info.has_normals ? "yes" : "no") << "\n";
        out << "  colours       " << (info.has_colors ? "yes" : "no") << "\n";
        if (!info.scalar_fields.empty()) {
            out << "  scalar fields ";
            for (std::size_t i = 0; i < info.scalar_fields.size(); ++i) out << (i ? ", " : "") << info.scalar_fields[i];
            out << "\n";
        }
    }
    if (info.sh_degree) {
        out << "  SH degree     " << *info.sh_degree << "\n";
        out << "  axes          " << info.convention << (info.surfels ? "; 2D Gaussians (surfels)" : "")
            << (info.antialiased ? "; antialiased" : "") << "\n";
    }
    if (info.mean_opacity) out << "  mean opacity  " << *info.mean_opacity << "\n";
    if (info.anisotropy) {
        const auto& a = *info.anisotropy;
        out << std::scientific << std::setprecision(3);
        out << "  anisotropy ρ  min " << a.min << "  median " << a.median << "  max " << a.max << "\n";
        out << "  log10 ρ histogram (half decades from " << std::fixed << std::setprecision(1) << a.histogram_log10_low
            << " to " << a.histogram_log10_high << ")\n";
        const std::size_t peak = std::max<std::size_t>(1, *std::max_element(a.histogram.begin(), a.histogram.end()));
        const double width = (a.histogram_log10_high - a.histogram_log10_low) / static_cast<double>(a.histogram.size());
        // Rows from the first to the last filled bin: the fixed grid's empty ends say nothing.
        std::size_t first = 0, last = a.histogram.size();
        while (first < last && a.histogram[first] == 0) ++first;
        while (last > first && a.histogram[last - 1] == 0) --last;
        for (std::size_t b = first; b < last; ++b) {
            const double lo = a.histogram_log10_low + width * static_cast<double>(b);
            out << "    [" << std::setw(4) << lo << ", " << std::setw(4) << lo + width << ") " << std::setw(9)
                << a.histogram[b] << " " << std::string(a.histogram[b] * 40 / peak, '#') << "\n";
        }
    }
    for (const auto& warning : info.warnings) out << "  warning: " << warning << "\n";
    return out.str();
}

}  // namespace mrc::inspect
