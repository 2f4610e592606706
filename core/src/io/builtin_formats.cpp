// The built-in importers and exporters, wrapping the format readers and writers for the registry.
#include "mrc/io/load.h"
#include "mrc/io/ply_formats.h"
#include "mrc/util/error.h"
#include "mrc/util/mapped_file.h"

#include <cstring>

namespace mrc::io {

namespace {

bool hasPlyMagic(std::span<const std::uint8_t> head) {
    return head.size() >= 4 && std::memcmp(head.data(), "ply", 3) == 0 && (head[3] == '\n' || head[3] == '\r');
}

class PlyImporter final : public plugin::Importer {
public:
    std::string name() const override { return "ply"; }
    std::string description() const override {
        return "PLY point clouds and INRIA-layout 3DGS files (INRIA, Nerfstudio, gsplat, Postshot), ASCII and binary";
    }
    std::vector<std::string> extensions() const override { return {"ply"}; }
    int probe(std::span<const std::uint8_t> head, const std::string&) const override { return hasPlyMagic(head) ? 90 : 0; }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues&) const override {
        const MappedFile file(path);
        const ply::Header header = ply::parseHeader(file.bytes(), path);
        plugin::ImportResult result{PointCloud{}, {}, LengthUnit::Metres};
        switch (classifyPly(header)) {
            case PlyContent::Gaussians: result.data = readPlyGaussians(file.bytes(), path, result.report); break;
            case PlyContent::Mesh:
                result.report.warn(path + ": faces ignored, reading the vertices as a point cloud");
                [[fallthrough]];
            case PlyContent::PointCloud: result.data = readPlyPointCloud(file.bytes(), path, result.report); break;
        }
        return result;
    }
};

class PlyPointCloudExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "ply-point-cloud"; }
    std::string description() const override { return "PLY point cloud with normals, colours and scalar fields"; }
    std::vector<plugin::ParameterSpec> parameters() const override {
        return {{"encoding", plugin::ParameterType::Choice, "binary (little-endian) or ascii", "",
                 std::string("binary"), {}, {}, {"binary", "ascii"}}};
    }
    std::vector<std::string> extensions() const override { return {"ply"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::PointCloud; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues& options) const override {
        const bool ascii = options.getString(parameters(), "encoding") == "ascii";
        writePlyPointCloud(path, std::get<PointCloud>(data),
                           ascii ? PlyEncodingChoice::Ascii : PlyEncodingChoice::BinaryLittleEndian);
    }
};

class InriaPlyExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "inria-ply"; }
    std::string description() const override { return "INRIA-layout 3DGS PLY (62 floats per splat at SH degree 3)"; }
    std::vector<std::string> extensions() const override { return {"ply"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::GaussianCloud; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues&) const override {
        writePlyGaussians(path, std::get<GaussianCloud>(data));
    }
};

}  // namespace

void registerBuiltinFormats(plugin::Registry& registry) {
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<PlyImporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<PlyPointCloudExporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<InriaPlyExporter>()));
}

}  // namespace mrc::io
