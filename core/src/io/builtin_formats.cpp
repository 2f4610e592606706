// The built-in importers and exporters, wrapping the format readers and writers for the registry.
#include "mrc/io/load.h"
#include "mrc/io/ply_formats.h"
#include "mrc/io/splat_formats.h"
#include "mrc/io/mesh_formats.h"
#include "mrc/io/mesh_writers.h"
#include "mrc/io/point_formats.h"
#include "mrc/util/error.h"
#include "mrc/util/mapped_file.h"
#include "mrc/util/translatable.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <filesystem>

namespace mrc::io {

namespace {

// Maps the file and hands its bytes and the report to `read`, which returns the asset data.
template <typename Read>
plugin::ImportResult readMapped(const std::string& path, Read read) {
    const MappedFile file(path);
    plugin::ImportResult result{PointCloud{}, {}, LengthUnit::Metres};
    result.data = read(file.bytes(), result.report);
    return result;
}

bool hasPlyMagic(std::span<const std::uint8_t> head) {
    return head.size() >= 4 && std::memcmp(head.data(), "ply", 3) == 0 && (head[3] == '\n' || head[3] == '\r');
}

const plugin::ParameterSpec kUnitsSpec{
    "units", plugin::ParameterType::Choice,
    translatable("PipelineParameters", "Length unit of the file's coordinates: auto (what the file states; otherwise metres, or "
                                       "millimetres when the model is over 100 units across, with a warning), m, cm, mm, in or ft"),
    "", std::string("auto"), {}, {}, {"auto", "m", "cm", "mm", "in", "ft"}};

// The unit the user chose, else the file's own, else a guess from the extent (reported).
LengthUnit resolveUnits(const std::string& choice, const std::optional<LengthUnit>& stated, const FloatArray& xyz,
                        const std::string& path, io::ReadReport& report) {
    if (choice != "auto") return lengthUnitFromString(choice);
    if (stated) return *stated;
    // The model's extent: its bounding box's largest side (not twice the farthest coordinate).
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], xyz[i + k]);
            hi[k] = std::max(hi[k], xyz[i + k]);
        }
    float extent = 0.0f;
    for (int k = 0; k < 3; ++k) extent = std::max(extent, hi[k] - lo[k]);
    if (extent > 100.0f) {
        report.warn(sentence("ReadWarning", "%1: the file states no unit and spans %2 units: taken as millimetres (set %3 to override)")
                        .with(path, std::lround(extent), sentence("Setting", "the units option")));
        return LengthUnit::Millimetres;
    }
    return LengthUnit::Metres;
}

// The up axis a PLY header comment states: Nerfstudio writes "Vertical Axis: z", Brush
// "Vertical axis: y" or a vector such as "0 -1 0". "" when no comment says.
std::string upAxisOfPlyComments(const std::vector<std::string>& comments) {
    for (const std::string& comment : comments) {
        std::string lower;
        for (char c : comment) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const auto at = lower.find("vertical axis:");
        if (at == std::string::npos) continue;
        std::istringstream rest(lower.substr(at + 14));
        std::string first;
        rest >> first;
        if (first == "x" || first == "y" || first == "z") return "+" + first;
        if ((first.size() == 2) && (first[0] == '+' || first[0] == '-') && (first[1] == 'x' || first[1] == 'y' || first[1] == 'z')) return first;
        // A vector: the axis of its largest component, with that component's sign.
        double v[3] = {0, 0, 0};
        std::istringstream numbers(lower.substr(at + 14));
        if (!(numbers >> v[0] >> v[1] >> v[2])) continue;
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (std::abs(v[k]) > std::abs(v[axis])) axis = k;
        if (v[axis] == 0.0) continue;
        return std::string(v[axis] < 0 ? "-" : "+") + "xyz"[axis];
    }
    return "";
}

class PlyImporter final : public plugin::Importer {
public:
    std::string name() const override { return "ply"; }
    std::string description() const override {
        return "PLY point clouds, INRIA-layout 3DGS (INRIA, Nerfstudio, gsplat, Postshot) and PlayCanvas compressed PLY";
    }
    std::vector<std::string> extensions() const override { return {"ply"}; }
    // PLY states no unit. Meshes get the extent guess as other unitless mesh formats do; splats
    // and scans are metres (what every 3DGS trainer and scanner writes) unless the user says.
    std::vector<plugin::ParameterSpec> parameters() const override { return {kUnitsSpec}; }
    int probe(std::span<const std::uint8_t> head, const std::string&) const override { return hasPlyMagic(head) ? 90 : 0; }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues& options) const override {
        const MappedFile file(path);
        const ply::Header header = ply::parseHeader(file.bytes(), path);
        plugin::ImportResult result{PointCloud{}, {}, LengthUnit::Metres};
        const std::string units = options.getString(parameters(), "units");
        switch (classifyPly(header)) {
            case PlyContent::CompressedGaussians:
                result.data = readCompressedPly(file.bytes(), path, result.report);
                break;
            case PlyContent::Gaussians: result.data = readPlyGaussians(file, result.report); break;
            case PlyContent::Mesh: {
                TriangleMesh mesh = readMesh(path, result.report);
                result.units = resolveUnits(units, std::nullopt, mesh.vertices, path, result.report);
                result.up_axis = upAxisOfPlyComments(header.comments);
                result.data = std::move(mesh);
                return result;
            }
            case PlyContent::PointCloud: result.data = readPlyPointCloud(file, result.report); break;
        }
        if (units != "auto") result.units = lengthUnitFromString(units);
        result.up_axis = upAxisOfPlyComments(header.comments);
        return result;
    }
};

class PlyMeshExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "ply-mesh"; }
    std::string description() const override { return "Binary PLY mesh: vertices, normals, vertex colours, triangles"; }
    std::vector<std::string> extensions() const override { return {"ply"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::Mesh; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues&) const override {
        writePlyMesh(path, std::get<TriangleMesh>(data));
    }
};

class ObjMeshExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "obj"; }
    std::string description() const override { return "Wavefront OBJ mesh: vertices (with colours), normals, triangles; no materials"; }
    std::vector<std::string> extensions() const override { return {"obj"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::Mesh; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues&) const override {
        writeObjMesh(path, std::get<TriangleMesh>(data));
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

std::uint32_t leU32(std::span<const std::uint8_t> head, std::size_t offset) {
    std::uint32_t v = 0;
    if (head.size() >= offset + 4) std::memcpy(&v, head.data() + offset, 4);
    return v;
}

class SpzImporter final : public plugin::Importer {
public:
    std::string name() const override { return "spz"; }
    std::string description() const override { return "SPZ (Niantic, Scaniverse) versions 1-4"; }
    std::vector<plugin::ParameterSpec> parameters() const override {
        return {{"axes", plugin::ParameterType::Choice,
                 translatable("PipelineParameters", "Axes the file's coordinates are in: auto (RUB for versions 3-4 as the "
                                                    "specification says, RDF for older files), RUB or RDF; splats are converted to RDF"),
                 "", std::string("auto"), {}, {}, {"auto", "RDF", "RUB"}}};
    }
    std::vector<std::string> extensions() const override { return {"spz"}; }
    int probe(std::span<const std::uint8_t> head, const std::string& path) const override {
        const std::uint32_t version = leU32(head, 4);
        if (leU32(head, 0) == 0x5053474e && version >= 1 && version <= 4) return 100;
        if (head.size() >= 2 && head[0] == 0x1f && head[1] == 0x8b) return extensionOf(path) == "spz" ? 95 : 10;
        return 0;
    }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues& options) const override {
        SpzReadOptions spz;
        const std::string axes = options.getString(parameters(), "axes");
        spz.file_axes = axes == "auto" ? AxisConvention::Unknown : axisConventionFromString(axes);
        return readMapped(path, [&](auto bytes, io::ReadReport& report) { return readSpz(bytes, path, report, spz); });
    }
};

class SplatImporter final : public plugin::Importer {
public:
    std::string name() const override { return "splat"; }
    std::string description() const override { return "antimatter15 .splat (32 bytes per splat, no SH)"; }
    std::vector<std::string> extensions() const override { return {"splat"}; }
    int probe(std::span<const std::uint8_t>, const std::string& path) const override {
        // Headerless: only the name can tell.
        return extensionOf(path) == "splat" ? 60 : 0;
    }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues&) const override {
        return readMapped(path, [&](auto bytes, io::ReadReport& report) { return readSplat(bytes, path, report); });
    }
};

class KsplatImporter final : public plugin::Importer {
public:
    std::string name() const override { return "ksplat"; }
    std::string description() const override { return "GaussianSplats3D .ksplat, compression levels 0-2"; }
    std::vector<std::string> extensions() const override { return {"ksplat"}; }
    int probe(std::span<const std::uint8_t> head, const std::string& path) const override {
        std::error_code ec;
        const auto size = std::filesystem::file_size(path, ec);
        if (ec || !looksLikeKsplat(head, size)) return 0;
        return extensionOf(path) == "ksplat" ? 95 : 20;
    }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues&) const override {
        return readMapped(path, [&](auto bytes, io::ReadReport& report) { return readKsplat(bytes, path, report); });
    }
};

class SogImporter final : public plugin::Importer {
public:
    std::string name() const override { return "sog"; }
    std::string description() const override { return "PlayCanvas SOG version 2 (.sog bundle or meta.json folder)"; }
    std::vector<std::string> extensions() const override { return {"sog", "json"}; }
    int probe(std::span<const std::uint8_t> head, const std::string& path) const override {
        return looksLikeSog(head, path) ? 95 : 0;
    }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues&) const override {
        plugin::ImportResult result{GaussianCloud{}, {}, LengthUnit::Metres};
        result.data = readSog(path, result.report);
        return result;
    }
};

class SpzExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "spz"; }
    std::string description() const override { return "SPZ version 4 (ZSTD streams) or 3 (gzip)"; }
    std::vector<plugin::ParameterSpec> parameters() const override {
        return {{"version", plugin::ParameterType::Int, "SPZ version to write: 4 (ZSTD) or 3 (gzip)", "",
                 std::int64_t{4}, 3.0, 4.0}};
    }
    std::vector<std::string> extensions() const override { return {"spz"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::GaussianCloud; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues& options) const override {
        SpzWriteOptions spz;
        spz.version = static_cast<int>(options.getInt(parameters(), "version"));
        writeSpz(path, std::get<GaussianCloud>(data), spz);
    }
};

class SplatExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "splat"; }
    std::string description() const override { return "antimatter15 .splat (drops SH bands above 0)"; }
    std::vector<std::string> extensions() const override { return {"splat"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::GaussianCloud; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues&) const override {
        // .splat states no axes and its readers take COLMAP's (RDF): world-frame splats (RUB) turn back.
        const auto& cloud = std::get<GaussianCloud>(data);
        if (cloud.convention != AxisConvention::RUB) return writeSplat(path, cloud);
        GaussianCloud rdf = cloud;
        flipRdfRub(rdf);
        writeSplat(path, rdf);
    }
};

class MeshImporter final : public plugin::Importer {
public:
    std::string name() const override { return "mesh"; }
    std::string description() const override { return "Meshes through assimp: OBJ+MTL, glTF/GLB, FBX, PLY, DAE, STL"; }
    std::vector<plugin::ParameterSpec> parameters() const override { return {kUnitsSpec}; }
    std::vector<std::string> extensions() const override { return {"obj", "gltf", "glb", "fbx", "dae", "stl", "3ds", "off"}; }
    int probe(std::span<const std::uint8_t> head, const std::string& path) const override {
        const std::string extension = extensionOf(path);
        if (extension == "glb" && head.size() >= 4 && std::memcmp(head.data(), "glTF", 4) == 0) return 100;
        if (extension == "fbx" && head.size() >= 18 && std::memcmp(head.data(), "Kaydara FBX Binary", 18) == 0) return 100;
        return extension != "ply" && meshExtensionSupported(extension) ? 60 : 0;
    }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues& options) const override {
        plugin::ImportResult result{TriangleMesh{}, {}, LengthUnit::Metres};
        MeshFileFacts facts;
        TriangleMesh mesh = readMesh(path, result.report, &facts);
        result.units = resolveUnits(options.getString(parameters(), "units"), facts.stated_units, mesh.vertices, path,
                                    result.report);
        result.up_axis = facts.up_axis;
        result.up_axis_by_format = facts.up_axis_by_format;
        result.data = std::move(mesh);
        return result;
    }
};

class PcdImporter final : public plugin::Importer {
public:
    std::string name() const override { return "pcd"; }
    std::string description() const override { return "PCL point clouds (PCD v0.7: ascii, binary, binary_compressed)"; }
    std::vector<std::string> extensions() const override { return {"pcd"}; }
    int probe(std::span<const std::uint8_t> head, const std::string& path) const override {
        if (looksLikePcd(head)) return 100;
        return extensionOf(path) == "pcd" ? 50 : 0;
    }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues&) const override {
        return readMapped(path, [&](auto bytes, io::ReadReport& report) { return readPcd(bytes, path, report); });
    }
};

class TextPointsImporter final : public plugin::Importer {
public:
    std::string name() const override { return "xyz"; }
    std::string description() const override { return "Text point lists (XYZ, CSV, TXT, ASC), optional header line"; }
    std::vector<std::string> extensions() const override { return {"xyz", "csv", "txt", "asc"}; }
    int probe(std::span<const std::uint8_t>, const std::string& path) const override {
        const auto e = extensions();
        return std::find(e.begin(), e.end(), extensionOf(path)) != e.end() ? 60 : 0;
    }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues&) const override {
        return readMapped(path, [&](auto bytes, io::ReadReport& report) { return readTextPoints(bytes, path, report); });
    }
};

class QuestScanImporter final : public plugin::Importer {
public:
    std::string name() const override { return "quest-scan"; }
    std::string description() const override {
        return "MR-Compare Quest 3 scan (int32 count, float32 x y z, anchor-relative, Unity axes)";
    }
    std::vector<plugin::ParameterSpec> parameters() const override {
        return {{"unity_axes", plugin::ParameterType::Bool,
                 translatable("PipelineParameters", "The points are in Unity's left-handed axes (as the headset app writes "
                                                    "them): negate z into the right-handed frame"),
                 "", true}};
    }
    std::vector<std::string> extensions() const override { return {"bin", "qscan"}; }
    int probe(std::span<const std::uint8_t> head, const std::string& path) const override {
        std::error_code ec;
        const auto size = std::filesystem::file_size(path, ec);
        if (ec || !looksLikeQuestScan(head, size)) return 0;
        const auto e = extensions();
        return std::find(e.begin(), e.end(), extensionOf(path)) != e.end() ? 90 : 30;
    }
    plugin::ImportResult read(const std::string& path, const plugin::ParameterValues& options) const override {
        const bool unity_axes = options.getBool(parameters(), "unity_axes");
        return readMapped(path, [&](auto bytes, io::ReadReport& report) { return readQuestScan(bytes, path, report, unity_axes); });
    }
};

class PcdExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "pcd"; }
    std::string description() const override { return "PCD v0.7 point cloud"; }
    std::vector<plugin::ParameterSpec> parameters() const override {
        return {{"encoding", plugin::ParameterType::Choice, "binary, binary_compressed (LZF) or ascii", "",
                 std::string("binary"), {}, {}, {"binary", "binary_compressed", "ascii"}}};
    }
    std::vector<std::string> extensions() const override { return {"pcd"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::PointCloud; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues& options) const override {
        const std::string encoding = options.getString(parameters(), "encoding");
        writePcd(path, std::get<PointCloud>(data),
                 encoding == "ascii" ? PcdEncoding::Ascii
                 : encoding == "binary_compressed" ? PcdEncoding::BinaryCompressed
                                                   : PcdEncoding::Binary);
    }
};

class TextPointsExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "xyz"; }
    std::string description() const override { return "Text point list with a header line (comma-separated for .csv)"; }
    std::vector<std::string> extensions() const override { return {"xyz", "csv", "txt"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::PointCloud; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues&) const override {
        writeTextPoints(path, std::get<PointCloud>(data), extensionOf(path) == "csv" ? ',' : ' ');
    }
};

class QuestScanExporter final : public plugin::Exporter {
public:
    std::string name() const override { return "quest-scan"; }
    std::string description() const override { return "MR-Compare Quest 3 scan (Unity axes)"; }
    std::vector<std::string> extensions() const override { return {"bin", "qscan"}; }
    bool accepts(AssetKind kind) const override { return kind == AssetKind::PointCloud; }
    void write(const std::string& path, const AssetData& data, const plugin::ParameterValues&) const override {
        writeQuestScan(path, std::get<PointCloud>(data));
    }
};

}  // namespace

void registerBuiltinFormats(plugin::Registry& registry) {
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<PlyImporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<PlyPointCloudExporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<PlyMeshExporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<ObjMeshExporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<InriaPlyExporter>()));
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<SpzImporter>()));
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<SplatImporter>()));
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<KsplatImporter>()));
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<SogImporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<SpzExporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<SplatExporter>()));
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<MeshImporter>()));
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<PcdImporter>()));
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<TextPointsImporter>()));
    registry.add(std::shared_ptr<const plugin::Importer>(std::make_shared<QuestScanImporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<PcdExporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<TextPointsExporter>()));
    registry.add(std::shared_ptr<const plugin::Exporter>(std::make_shared<QuestScanExporter>()));
}

}  // namespace mrc::io
